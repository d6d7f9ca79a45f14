// ablation --render: the first seed of every scenario and controller rendered into its run's
// folder as render renders a run (frames/, video.mp4, composite.png), on the run's own worker
// thread; then, per scenario, the controllers side by side on that seed in one grid
// (side_by_side/<scenario>/frames/ and video.mp4).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "batch/ablation.h"
#include "cli/render_options.h"

namespace mmbench {

class AblationRender final : public AblationWatch {
 public:
  // Renders with `options` (enabled); the grid's tiles in the order of `controllers` (as given
  // on the command line, a repeated id once).
  AblationRender(RenderOptions options, const std::vector<std::string>& controllers);

  std::string Identity() const override;
  // The render options against the scenario's scene and duration, and its picture twin.
  void Check(const Scenario& scenario) override;
  bool Watches(const std::string& scenario, const std::string& controller,
               std::uint64_t seed) const override;
  std::unique_ptr<RunWatcher> Watch(const RunSpec& spec, const Scene& scene,
                                    const std::string& dir) override;
  void Finish(const Ablation& ablation, const std::string& staging, int jobs) override;

  // What was made, a line each, to print once the ablation is written.
  std::string Report() const;

 private:
  RenderOptions options_;
  std::vector<std::string> controllers_;
  std::string report_;
};

}  // namespace mmbench
