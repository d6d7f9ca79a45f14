// Off-screen frames per second at 640x480 (OSMesa), with the picture twin's meshes
// (models/scene.visuals.xml) and with the physics scene's capsules, along a closed-loop run of
// the paper's high-dynamic scenario: each frame draws the state 1/30 s after the one before,
// overlay included; the physics between frames is not timed. A benchmark, not a test:
//   build/benchmarks/render_speed [frames]
#include <chrono>
#include <cstdio>
#include <string>

#include "render/frame_renderer.h"
#include "render/picture_model.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"

int main(int argc, char** argv) {
  using namespace mmbench;
  const int frames = argc > 1 ? std::stoi(argv[1]) : 300;
  const Scenario s =
      LoadScenario(std::string(MMBENCH_SOURCE_DIR) + "/scenarios/paper/high_dynamic.yaml");
  const Scene scene(s);
  std::printf("%-22s %10s %12s  (640x480, %d frames, 1/30 s apart from t = 15 s)\n", "model",
              "frames/s", "ms/frame", frames);
  for (const bool twin : {true, false}) {
    PictureModel p(scene.model(), twin ? s.robot.scene : "");
    ScenarioEpisode run(scene, s);
    while (run.episode().data()->time < 15.0) run.episode().Step();
    FrameRenderer renderer(p.model(), 640, 480);
    CameraView view;
    view.camera = mj_name2id(p.model(), mjOBJ_CAMERA, "tool_closeup");
    renderer.SetView(view);
    Image image;
    double drawing = 0.0;
    for (int f = 0; f < frames; ++f) {
      const double until = run.episode().data()->time + 1.0 / 30.0;
      while (run.episode().data()->time < until && run.episode().Step()) {
      }
      const auto t0 = std::chrono::steady_clock::now();
      renderer.SetState(p.Sync(run.episode().data()));
      renderer.Draw("time\ncontroller", "15 s\nC1", image);
      drawing += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    std::printf("%-22s %10.1f %12.2f\n", twin ? "twin (UR5e meshes)" : "physics (capsules)",
                frames / drawing, 1e3 * drawing / frames);
  }
}
