#include "robot_import/mount_search.h"

#include <cmath>

#include "config/problems.h"
#include "config/yaml_writer.h"

namespace mmbench {

std::string MountText(const Mount& m) {
  return "(" + FormatMilli(m[0]) + ", " + FormatMilli(m[1]) + ", " + FormatMilli(m[2]) + ")";
}

std::vector<Mount> DeckMounts(const Mount& first) {
  std::vector<Mount> mounts;
  const int offsets = static_cast<int>(std::round(kMaxDeckOffset / kMountStep));
  const int risers = static_cast<int>(std::round(kMaxRiser / kMountStep));
  for (int r = 0; r <= risers; ++r) {
    for (int o = r == 0 ? 1 : 0; o <= offsets; ++o) {
      mounts.push_back({first[0], first[1] + o * kMountStep, first[2] + r * kMountStep});
    }
  }
  return mounts;
}

namespace {

bool Good(const TaskLayout& l) {
  return l.clearance >= kLayoutClearance && l.min_singular >= kGoodSingular;
}

}  // namespace

MountedLayout MountArm(
    const Mount& first, bool search, const Scenario& task_scenario, const std::string& source,
    const std::function<std::optional<TaskLayout>(const Mount&, LayoutFailure&)>& lay_out) {
  LayoutFailure at_first;
  if (std::optional<TaskLayout> layout = lay_out(first, at_first)) return {first, *layout, 0, 0, ""};
  if (!search) {
    throw InputError({source, 0, 0}, "",
                     LayoutRefusal(task_scenario, at_first.from_start,
                                   " (the mount --base-mount's, not searched)", at_first, "") +
                         "; try another --base-mount");
  }
  const std::vector<Mount> mounts = DeckMounts(first);
  std::optional<MountedLayout> best;
  LayoutFailure best_failure = at_first;
  Mount best_failure_at = first;
  int searched = 0;
  for (const Mount& m : mounts) {
    ++searched;
    LayoutFailure failure;
    const std::optional<TaskLayout> layout = lay_out(m, failure);
    if (!layout) {
      if (failure.reached > best_failure.reached) best_failure = failure, best_failure_at = m;
      continue;
    }
    if (!best || BetterLayout(*layout, best->layout))
      best = MountedLayout{m, *layout, searched, 0, ""};
    if (Good(*layout)) break;
  }
  if (best) {
    best->tried = searched;
    best->why_moved = "at the world's mount " + MountText(first) + " " + at_first.from_start +
                      " and, with the task moved " + FormatMilli(at_first.shift) + " m, " +
                      at_first.best;
    // the chosen mount's scene is the one written last only when the search stopped there
    if (best->searched != searched) {
      LayoutFailure unused;
      lay_out(best->mount, unused);
    }
    return *best;
  }
  throw InputError(
      {source, 0, 0}, "",
      LayoutRefusal(task_scenario, at_first.from_start,
                    ", nor from any of the " + std::to_string(mounts.size()) +
                        " mounts searched on the base's deck (up to " +
                        FormatDouble(kMaxDeckOffset) + " m towards the wall, on risers up to " +
                        FormatDouble(kMaxRiser) + " m)",
                    best_failure, "at the mount " + MountText(best_failure_at) + " "));
}

}  // namespace mmbench
