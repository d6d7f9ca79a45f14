// Where on the base the import mounts an arm: at the world's mount (or --base-mount) when the
// wiping task can be laid out there (robot_import/task_layout.h), else, searched, at the first of
// the candidate mounts on the base's deck, nearest first, whose layout keeps the links clear of
// the wall and away from a singularity (docs/robot_import.md#the-mount).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "robot_import/task_layout.h"
#include "scenario/scenario.h"

namespace mmbench {

// The search's bounds (m): across the deck towards the wall (the MiR's deck is 0.584 m wide, so
// its edge is 0.292 m from the world's mount: 0.2 leaves 9 cm for the arm's own base) and up on a
// riser, a column from the deck to the mount; in steps of kMountStep.
inline constexpr double kMountStep = 0.1, kMaxDeckOffset = 0.2, kMaxRiser = 0.3;
// A searched layout is taken at once when its path keeps at least this from a singularity
// (m/rad; the UR5e's own at the world's mount: 0.104).
inline constexpr double kGoodSingular = 0.05;

using Mount = std::array<double, 3>;  // in the base frame; the wall is along its +y

// "(x, y, z)" in mm-rounded metres
std::string MountText(const Mount& m);

// The mounts searched beside `first`, in the order tried: on the deck towards the wall, then on
// each riser, each also towards the wall.
std::vector<Mount> DeckMounts(const Mount& first);

struct MountedLayout {
  Mount mount{};
  TaskLayout layout;
  int searched = 0;       // which of the deck's mounts it is, 1-based (0: the first mount's)
  int tried = 0;          // the deck's mounts laid out
  std::string why_moved;  // "" at the first mount, else what stopped the task there
};

// Lays out the task with `lay_out(mount, failure)` (which writes the arm's scene at `mount` and
// calls PlaceTask) at `first`, and where that finds no layout and `search` is set at
// DeckMounts(first): the first clear of the wall (kLayoutClearance) with kGoodSingular, else the
// best by the same measure as PlaceTask's. Throws InputError naming `source` when none reaches
// the path, with the best found and what stopped it.
MountedLayout MountArm(
    const Mount& first, bool search, const Scenario& task_scenario, const std::string& source,
    const std::function<std::optional<TaskLayout>(const Mount&, LayoutFailure&)>& lay_out);

}  // namespace mmbench
