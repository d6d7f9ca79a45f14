#include "report/figure_order.h"

#include <algorithm>
#include <utility>

namespace mmbench::report {
namespace {

// A kind of figure: its file's stem is `prefix` followed by a scenario's name (`per_scenario`)
// or is `prefix` alone; `caption` has "%s" where the scenario goes.
struct Kind {
  std::string prefix;
  bool per_scenario;
  std::string caption;
};

// the figures in reading order: how each controller tracks the force, then the motion, then
// the comparisons over seeds, the base's motion (the disturbance) last
const std::vector<Kind>& AblationKinds() {
  static const std::vector<Kind> kinds = {
      {"force_", true,
       "Force tracking in %s: the measured normal force on the wall of every controller (seed 1) "
       "against the desired force, over the motion/force phase."},
      {"motion_", true,
       "Motion tracking in %s: the tool centre's position error along x, y and z of {I} of every "
       "controller (seed 1)."},
      {"degradation", false,
       "Force RMSE of every controller in low_dynamic and high_dynamic (mean and 95 % interval "
       "over the seeds that ended ok), with the relative degradation between them."},
      {"rmse_by_seed", false,
       "Force RMSE of every seed, per controller and scenario, with the mean; a run that did not "
       "end ok is marked and left out of the mean."},
      {"paired", false,
       "Paired differences: each controller's force RMSE minus each baseline's, seed by seed; "
       "the mean difference and its 95 % interval per scenario."},
      {"base_", true,
       "The mobile base's motion in %s: forward x, lateral y and yaw in {I} (seed 1 of C1), the "
       "disturbance the arm must reject."},
  };
  return kinds;
}

std::string Filled(std::string text, const std::string& scenario) {
  const size_t at = text.find("%s");
  if (at != std::string::npos) text.replace(at, 2, scenario);
  return text;
}

// the figures of `kinds` in their order, then the others in name order, named alone
std::vector<Figure> Ordered(const std::vector<fs::path>& pngs, const std::vector<Kind>& kinds,
                            const std::vector<std::string>& scenarios) {
  std::vector<std::pair<size_t, Figure>> ranked;  // rank, figure
  const size_t unknown = kinds.size() * (scenarios.size() + 1);
  for (const fs::path& png : pngs) {
    const std::string stem = png.stem().string();
    size_t rank = unknown;
    std::string caption;
    for (size_t k = 0; k < kinds.size() && rank == unknown; ++k) {
      const Kind& kind = kinds[k];
      if (!kind.per_scenario) {
        if (stem == kind.prefix) rank = k * (scenarios.size() + 1), caption = kind.caption;
        continue;
      }
      for (size_t s = 0; s < scenarios.size(); ++s) {
        if (stem == kind.prefix + scenarios[s]) {
          rank = k * (scenarios.size() + 1) + s;
          caption = Filled(kind.caption, scenarios[s]);
        }
      }
    }
    ranked.push_back({rank, {png, caption}});
  }
  std::stable_sort(ranked.begin(), ranked.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : a.second.png < b.second.png;
  });
  std::vector<Figure> figures;
  for (auto& [rank, figure] : ranked) figures.push_back(std::move(figure));
  return figures;
}

}  // namespace

std::vector<Figure> AblationFigures(const std::vector<fs::path>& pngs,
                                    const std::vector<std::string>& scenarios) {
  return Ordered(pngs, AblationKinds(), scenarios);
}

std::vector<Figure> RunFigures(const std::vector<fs::path>& pngs) {
  static const std::vector<Kind> kinds = {
      {"run", false,
       "The run over time (scripts/plot_run.py): its metric windows, the normal force against "
       "the desired one, the tool's position error, the base's motion, and the joint torques and "
       "speeds against their limits."},
      {"composite", false,
       "The robot at the composite's instants (mmbench render --composite): the last solid, the "
       "earlier ones fainter, each labelled with its time."},
  };
  return Ordered(pngs, kinds, {});
}

std::vector<Figure> Uncaptioned(const std::vector<fs::path>& pngs) {
  std::vector<Figure> figures;
  for (const fs::path& png : pngs) figures.push_back({png, ""});
  return figures;
}

}  // namespace mmbench::report
