// What a picture adds to the scene, checked in the picture: the arrows lie outside every moving
// body (MuJoCo's own ray cast), a label is text and not a box per glyph, labels that would
// overlap are set apart, and every frame carries the force plot.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <vector>

#include "render/frame_capture.h"
#include "render/frame_renderer.h"
#include "render/overlay.h"
#include "render/picture_model.h"
#include "render/png_reader.h"
#include "render/task_arrows.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"
#include "support/cli.h"
#include "support/twin.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

const std::string kWipe = std::string(MMBENCH_SOURCE_DIR) + "/scenarios/wipe.yaml";

// keeps a copy of the plant at the first physics step at or after `t`
class Snapshot : public EpisodeObserver {
 public:
  Snapshot(const mjModel* m, double t) : m_(m), t_(t) {}
  void OnStep(const mjData* d, const TaskReference&) override {
    if (!state_ && d->time >= t_ - 1e-9) {
      state_.reset(mj_makeData(m_));
      mj_copyData(state_.get(), m_, d);
    }
  }
  const mjData* state() const { return state_.get(); }

 private:
  const mjModel* m_;
  double t_;
  testing::DataPtr state_;
};

// how far a ray from `from` towards `to` goes before it meets a moving body's geom; infinity
// when it meets none (the floor and the wall are static, left out)
double FreeLength(const mjModel* m, const mjData* d, const std::array<double, 3>& from,
                  const std::array<double, 3>& to) {
  const mjtNum p[3] = {from[0], from[1], from[2]};
  const mjtNum v[3] = {to[0] - from[0], to[1] - from[1], to[2] - from[2]};
  const double length = std::hypot(v[0], v[1], v[2]);
  const mjtNum u[3] = {v[0] / length, v[1] / length, v[2] / length};
  int geom = -1;
  const double hit = mj_ray(m, d, p, u, nullptr, 0, -1, &geom);
  return hit < 0 ? INFINITY : hit;
}

TEST(PicturePartsTest, TheArrowsLieOutsideEveryMovingBody) {
  // in contact (from 20 s), the base driving at 0.2 m/s
  const Scenario s = LoadScenario(kWipe, {"duration=21.6"});
  const Scene scene(s);
  Snapshot at(scene.model(), 21.5);
  RunScenario(scene, s, nullptr, &at);
  ASSERT_NE(at.state(), nullptr);
  const mjModel* m = scene.model();
  const mjData* d = at.state();
  const SceneIndex& x = scene.index();
  const double force = MeasuredNormalForce(m, x, d);
  ASSERT_GT(force, 1.0);

  // the ray cast sees the tool: from 10 cm over its centre down, it meets the sphere's top
  const mjtNum* tool = d->geom_xpos + 3 * x.geom_tool;
  EXPECT_NEAR(FreeLength(m, d, {tool[0], tool[1], tool[2] + 0.1}, {tool[0], tool[1], tool[2]}),
              0.1 - scene.ToolRadius(), 1e-9);

  const std::vector<Arrow> arrows = TaskArrows(m, x, d, force);
  ASSERT_EQ(arrows.size(), 2u);
  for (const Arrow& a : arrows) {
    const double length = std::hypot(a.to[0] - a.from[0], a.to[1] - a.from[1], a.to[2] - a.from[2]);
    // no moving geom from the tail to the head, nor from the head back to the tail (a ray
    // starting inside a geom meets it where it leaves)
    EXPECT_GT(FreeLength(m, d, a.from, a.to), length) << a.from[0] << " " << a.from[2];
    EXPECT_GT(FreeLength(m, d, a.to, a.from), length) << a.to[0] << " " << a.to[2];
  }

  // the force: from the wall face towards the robot, 2 cm per N, over the tool's sphere
  const Arrow& f = arrows[0];
  EXPECT_DOUBLE_EQ(f.from[1], d->geom_xpos[3 * x.geom_wall + 1]);
  EXPECT_NEAR(f.from[1] - f.to[1], 0.02 * force, 1e-12);
  EXPECT_DOUBLE_EQ(f.from[0], tool[0]);
  EXPECT_GT(f.from[2], tool[2] + scene.ToolRadius());
  // the velocity: 1 m per m/s, its tail beyond the base's box (half 0.449 m long) ahead of it
  const Arrow& v = arrows[1];
  const double vx = d->qvel[x.base_dof[0]], vy = d->qvel[x.base_dof[1]];
  EXPECT_NEAR(v.to[0] - v.from[0], vx, 1e-12);
  EXPECT_NEAR(v.to[1] - v.from[1], vy, 1e-12);
  EXPECT_GT(v.from[0] - d->xpos[3 * x.body_base], 0.449);
  EXPECT_NEAR(vx, 0.2, 0.02);
}

// the picture of `d` with `labels` at `p_I`, 240x120, the tool's close-up
Image Labelled(FrameRenderer& renderer, const mjData* d, const std::vector<std::string>& labels,
               const std::array<double, 3>& p_I) {
  Image image;
  renderer.SetState(d);
  for (const std::string& label : labels) renderer.AddLabel(p_I, label);
  renderer.Draw("", "", image);
  return image;
}

TEST(PicturePartsTest, ALabelIsTextNotABoxPerGlyph) {
  const Scenario s = testing::DefaultScenario({"duration=0.01"});
  const Scene scene(s);
  const testing::DataPtr start = testing::StartState(scene.model(), scene, s);
  FrameRenderer renderer(scene.model(), 240, 120);
  CameraView view;
  view.lookat = {0.5, 0.0, 0.8};
  view.distance = 3.0;
  renderer.SetView(view);
  const Image plain = Labelled(renderer, start.get(), {}, view.lookat);
  const Image text = Labelled(renderer, start.get(), {"t = 28.6 s"}, view.lookat);

  // the pixels the label changed, and the box around them
  int changed = 0, x0 = text.width, x1 = -1, y0 = text.height, y1 = -1;
  for (int y = 0; y < text.height; ++y) {
    for (int x = 0; x < text.width; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * text.width + x);
      int change = 0;
      for (int c = 0; c < 3; ++c) change += std::abs(text.rgb[i + c] - plain.rgb[i + c]);
      if (change <= 24) continue;
      ++changed;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  }
  // drawn about the middle: white strokes on a grey box, no black glyph cells (MuJoCo's own
  // labels draw each glyph white in a black box here)
  ASSERT_GT(changed, 30);
  EXPECT_NEAR(0.5 * (x0 + x1), 120, 12);
  int white = 0, black = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const unsigned char* p = &text.rgb[3 * (static_cast<size_t>(y) * text.width + x)];
      white += p[0] > 200 && p[1] > 200 && p[2] > 200;
      black += p[0] < 30 && p[1] < 30 && p[2] < 30;
    }
  }
  const int box = (x1 - x0 + 1) * (y1 - y0 + 1);
  EXPECT_GT(white, 20);
  EXPECT_LT(white, box / 2);
  EXPECT_LT(black, box / 50) << black << " black of " << box << " pixels";
  ASSERT_EQ(renderer.label_corners().size(), 1u);
  const int margin = renderer.label_corners()[0][0] - x0;  // of the box, left of the text

  // a second label at the same point is set beside the first, clear of its box, at its height
  Labelled(renderer, start.get(), {"t = 28.6 s", "t = 29.2 s"}, view.lookat);
  const auto& corners = renderer.label_corners();
  ASSERT_EQ(corners.size(), 2u);
  EXPECT_EQ(corners[0][1], corners[1][1]);
  EXPECT_GE(corners[1][0] - corners[0][0], x1 - x0 + 1);
  // labels at the picture's right edge are moved back inside it, side by side
  Labelled(renderer, start.get(), {"t = 28.6 s", "t = 29.2 s"}, {view.lookat[0] + 1.2, 0.0, 0.8});
  ASSERT_EQ(renderer.label_corners().size(), 2u);
  EXPECT_LE(renderer.label_corners()[1][0] - margin + (x1 - x0 + 1), text.width);
  EXPECT_GE(renderer.label_corners()[1][0] - renderer.label_corners()[0][0], x1 - x0 + 1);
}

TEST(PicturePartsTest, EveryFrameCarriesTheForcePlot) {
  // the measured force's line, orange, in the plot's corner of the frame and nowhere else, a
  // second into contact (the desired force's line would hide it before)
  const Scenario s = LoadScenario(kWipe, {"duration=21"});
  const Scene scene(s);
  const testing::TempDir temp("plot_frames", false);
  FrameCaptureSettings settings;
  settings.schedule = {2, 20.9, 21};
  settings.width = 640;  // ablation --render's size
  settings.height = 360;
  settings.view.camera = mj_name2id(scene.model(), mjOBJ_CAMERA, "side");
  settings.controller = "C1";
  settings.directory = temp.path().string();
  PictureModel picture(scene.model(), s.robot.scene);
  FrameCapture frames(scene.model(), scene.index(), picture, settings);
  RunScenario(scene, s, nullptr, &frames);
  ASSERT_EQ(frames.frames_written(), 1);

  Image frame;
  ReadPng((temp.path() / "frame_00000.png").string(), frame);
  const mjrRect plot = ForcePlotViewport(frame.width, frame.height, true);
  int inside = 0, outside = 0;
  for (int y = 0; y < frame.height; ++y) {  // rows bottom up, as the plot's viewport
    for (int x = 0; x < frame.width; ++x) {
      const unsigned char* p = &frame.rgb[3 * (static_cast<size_t>(y) * frame.width + x)];
      if (std::abs(p[0] - 255) + std::abs(p[1] - 115) + std::abs(p[2] - 51) > 40) continue;
      const bool in = x >= plot.left && x < plot.left + plot.width && y >= plot.bottom &&
                      y < plot.bottom + plot.height;
      (in ? inside : outside)++;
    }
  }
  EXPECT_GT(inside, 20) << outside << " outside";
  EXPECT_LT(outside, inside / 10 + 5);
}

}  // namespace
}  // namespace mmbench
