#include "cli/ablation_render.h"

#include <algorithm>
#include <filesystem>

#include "render/frame_capture.h"
#include "render/frame_grid.h"
#include "render/picture_model.h"
#include "render/render_session.h"
#include "render/video.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

class RenderWatcher final : public RunWatcher {
 public:
  explicit RenderWatcher(std::unique_ptr<RenderSession> session) : session_(std::move(session)) {}
  void OnStep(const mjData* d, const TaskReference& reference) override {
    session_->OnStep(d, reference);
  }
  void Finish() override { session_->Finish(); }

 private:
  std::unique_ptr<RenderSession> session_;
};

std::string Joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

}  // namespace

AblationRender::AblationRender(RenderOptions options, const std::vector<std::string>& controllers)
    : options_(std::move(options)) {
  for (const std::string& id : controllers) {
    if (std::find(controllers_.begin(), controllers_.end(), id) == controllers_.end()) {
      controllers_.push_back(id);
    }
  }
}

std::string AblationRender::Identity() const { return "render seed 1 " + RenderIdentity(options_); }

void AblationRender::Check(const Scenario& scenario) {
  const Scene scene(scenario);
  ResolveRenderOptions(options_, scene, scenario);
  const PictureModel twin(scene.model(), scenario.robot.scene);  // a bad one is bad input
}

bool AblationRender::Watches(const std::string&, const std::string&, std::uint64_t seed) const {
  return seed == 1;
}

std::unique_ptr<RunWatcher> AblationRender::Watch(const RunSpec& spec, const Scene& scene,
                                                  const std::string& dir) {
  return std::make_unique<RenderWatcher>(MakeRenderSession(options_, scene, spec.scenario, dir));
}

void AblationRender::Finish(const Ablation& a, const std::string& staging, int jobs) {
  const bool ffmpeg = OnPath("ffmpeg");
  const std::string video =
      ffmpeg ? ", video.mp4" : "; no video.mp4: ffmpeg is not on the PATH (the frames are there)";
  std::string report =
      "render: seed 1 of every scenario and controller in runs/<scenario>/"
      "<controller>/seed_1/: frames/, composite.png" +
      video + "\n";

  // the controllers side by side, per scenario
  if (controllers_.size() < 2) {
    report += "side by side: one controller, no grid\n";
  }
  for (size_t s = 0; s < a.scenarios.size() && controllers_.size() >= 2; ++s) {
    const fs::path runs = fs::path(staging) / "runs" / a.scenarios[s];
    std::vector<std::string> dirs;
    for (const std::string& id : controllers_)
      dirs.push_back((runs / id / "seed_1/frames").string());
    const fs::path out = fs::path(staging) / "side_by_side" / a.scenarios[s];
    fs::remove_all(out);  // what a killed ablation left of it
    const int frames = TileFrames(dirs, (out / "frames").string(), jobs);
    const int columns = GridColumns(static_cast<int>(dirs.size()));
    report += "side by side: side_by_side/" + a.scenarios[s] + "/: " + Joined(controllers_) +
              " in " + std::to_string(columns) + "x" +
              std::to_string((dirs.size() + columns - 1) / columns) + ", " +
              std::to_string(frames) + " frames";
    if (frames > 0 && ffmpeg) {
      EncodeVideo((out / "frames" / kFramePattern).string(), options_.fps,
                  (out / "video.mp4").string());
      report += ", video.mp4";
    }
    report += "\n";
  }
  report_ = report;
}

std::string AblationRender::Report() const { return report_; }

}  // namespace mmbench
