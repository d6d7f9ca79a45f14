// Off-screen rendering, headless: a picture shows the robot, pictures at two times show where
// it moved, frames come at the scheduled times as PNGs of the requested size, the composite
// holds every instant, and rendering never changes the simulation.
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "record/output_dir.h"
#include "record/timeseries.h"
#include "render/composite.h"
#include "render/frame_capture.h"
#include "render/frame_renderer.h"
#include "render/picture_model.h"
#include "render/render_session.h"
#include "scene/scene.h"
#include "sim/run_scenario.h"
#include "support/cli.h"
#include "support/twin.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

// a PNG as libpng decodes it: 8-bit RGB, rows from the top
struct Decoded {
  int width = 0, height = 0;
  std::vector<png_byte> rgb;
};

Decoded ReadPng(const fs::path& path) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  Decoded out;
  if (!png_image_begin_read_from_file(&png, path.c_str())) {
    ADD_FAILURE() << path << ": " << png.message;
    return out;
  }
  png.format = PNG_FORMAT_RGB;
  out.width = static_cast<int>(png.width);
  out.height = static_cast<int>(png.height);
  out.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, out.rgb.data(), 0, nullptr)) {
    ADD_FAILURE() << path << ": " << png.message;
  }
  return out;
}

// where two pictures of the same size differ: how many pixels, and their mean column
struct Difference {
  int pixels = 0;
  double column = 0.0;
};

Difference Compare(const Image& a, const Image& b) {
  Difference d;
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const size_t i = 3 * (static_cast<size_t>(y) * a.width + x);
      int change = 0;
      for (int c = 0; c < 3; ++c) change += std::abs(a.rgb[i + c] - b.rgb[i + c]);
      if (change > 24) {
        ++d.pixels;
        d.column += x;
      }
    }
  }
  if (d.pixels > 0) d.column /= d.pixels;
  return d;
}

// a temporary path of this process, nothing there yet, removed with this object
struct TempDir : testing::TempDir {
  explicit TempDir(const std::string& name) : testing::TempDir(name, false) {}
};

// the default scenario with the base driving off at once, at 1 m/s, for `duration` seconds
Scenario Driving(double duration) {
  return testing::DefaultScenario({"duration=" + std::to_string(duration),
                                   "base.motion.start_time=0", "base.motion.forward_speed=1"});
}

// a camera fixed in the world, looking at the wall from behind the start pose: world +x is the
// picture's right
CameraView WorldView() {
  CameraView view;
  view.lookat = {0.8, 0.3, 0.6};
  view.distance = 4.0;
  view.azimuth = 90.0;
  view.elevation = -10.0;
  return view;
}

// keeps a copy of the plant at the first physics step at or after each of `times`
class Snapshots : public EpisodeObserver {
 public:
  Snapshots(const mjModel* m, std::vector<double> times) : m_(m), times_(std::move(times)) {}
  ~Snapshots() override {
    for (mjData* d : states_) mj_deleteData(d);
  }
  void OnStep(const mjData* d, const TaskReference&) override {
    if (states_.size() < times_.size() && d->time >= times_[states_.size()] - 1e-9) {
      states_.push_back(mj_makeData(m_));
      mj_copyData(states_.back(), m_, d);
    }
  }
  const std::vector<mjData*>& states() const { return states_; }

 private:
  const mjModel* m_;
  std::vector<double> times_;
  std::vector<mjData*> states_;
};

// the picture of `d` through `view`, 160x120, without overlay
Image Picture(FrameRenderer& renderer, const mjData* d) {
  Image image;
  renderer.SetState(d);
  renderer.Draw("", "", image);
  return image;
}

TEST(RenderTest, APictureShowsTheRobot) {
  const Scenario s = Driving(0.1);
  const Scene scene(s);
  Snapshots start(scene.model(), {0.0});
  RunScenario(scene, s, nullptr, &start);
  ASSERT_EQ(start.states().size(), 1u);

  // the same scene with the robot driven 50 m away: the background
  mjData* away = mj_makeData(scene.model());
  mj_copyData(away, scene.model(), start.states()[0]);
  away->qpos[scene.index().base_qpos[0]] += 50.0;
  mj_forward(scene.model(), away);

  // the robot's pixels differ from the background, around the middle of the picture
  FrameRenderer renderer(scene.model(), 160, 120);
  renderer.SetView(WorldView());
  const Image robot = Picture(renderer, start.states()[0]);
  const Difference d = Compare(robot, Picture(renderer, away));
  mj_deleteData(away);
  EXPECT_GT(d.pixels, robot.width * robot.height / 50);
  EXPECT_GT(d.column, 0.25 * robot.width);
  EXPECT_LT(d.column, 0.75 * robot.width);
}

TEST(RenderTest, PicturesAtTwoTimesShowWhereTheRobotMoved) {
  const Scenario s = Driving(1.6);
  const Scene scene(s);
  Snapshots run(scene.model(), {0.5, 1.5});
  RunScenario(scene, s, nullptr, &run);
  ASSERT_EQ(run.states().size(), 2u);

  // the base drove about 1 m along +x: what changed lies where the robot left and where it came
  // to, the robot itself on the right of where it was
  FrameRenderer renderer(scene.model(), 160, 120);
  renderer.SetView(WorldView());
  const Image before = Picture(renderer, run.states()[0]);
  const Image after = Picture(renderer, run.states()[1]);
  const Difference moved = Compare(before, after);
  EXPECT_GT(moved.pixels, before.width * before.height / 50);

  mjData* away = mj_makeData(scene.model());
  mj_copyData(away, scene.model(), run.states()[0]);
  away->qpos[scene.index().base_qpos[0]] += 50.0;
  mj_forward(scene.model(), away);
  const Image background = Picture(renderer, away);
  mj_deleteData(away);
  EXPECT_GT(Compare(after, background).column - Compare(before, background).column,
            0.1 * before.width);
}

TEST(RenderTest, FramesComeAtTheRateAsPngsOfTheRequestedSize) {
  const Scenario s = Driving(0.7);
  const Scene scene(s);
  const TempDir temp("frames");
  const fs::path& dir = temp.path();
  FrameCaptureSettings settings;
  settings.schedule = {20, 0.1, 0.6};
  settings.width = 64;
  settings.height = 48;
  settings.view.camera = mj_name2id(scene.model(), mjOBJ_CAMERA, "tool_closeup");
  settings.controller = s.control.controller;
  settings.directory = dir.string();
  PictureModel picture(scene.model(), s.robot.scene);
  FrameCapture frames(scene.model(), scene.index(), picture, settings);
  RunScenario(scene, s, nullptr, &frames);

  // (0.6 - 0.1) s x 20 frames/s, each a 64x48 PNG that is not one flat colour
  EXPECT_EQ(frames.frames_scheduled(), 10);
  EXPECT_EQ(frames.frames_written(), 10);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const Decoded image = ReadPng(e.path());
    EXPECT_EQ(image.width, 64) << e.path();
    EXPECT_EQ(image.height, 48) << e.path();
    bool flat = true;
    for (size_t i = 3; i < image.rgb.size(); ++i) flat = flat && image.rgb[i] == image.rgb[i % 3];
    EXPECT_FALSE(flat) << e.path();
    ++files;
  }
  EXPECT_EQ(files, 10);
  EXPECT_TRUE(fs::exists(dir / "frame_00009.png"));
}

TEST(RenderTest, TheScheduleCountsEveryFrameBeforeTheEnd) {
  EXPECT_EQ((FrameSchedule{30, 0, 1}.Count()), 30);
  EXPECT_EQ((FrameSchedule{10, 0.2, 1.0}.Count()), 8);
  EXPECT_EQ((FrameSchedule{30, 0, 1.05}.Count()), 32);  // the last at 1.0333 s
  EXPECT_DOUBLE_EQ((FrameSchedule{30, 2, 3}.Time(3)), 2.1);
}

TEST(RenderTest, TheCompositeHoldsEveryInstantReached) {
  const Scenario s = Driving(1.2);
  const Scene scene(s);
  PictureModel picture(scene.model(), s.robot.scene);
  CompositeCapture composite(scene.model(), scene.index(), picture, {1.0, 0.1, 0.5, 5.0});
  RunScenario(scene, s, nullptr, &composite);
  EXPECT_EQ(composite.times(), (std::vector<double>{0.1, 0.5, 1.0, 5.0}));
  EXPECT_EQ(composite.instants_taken(), 3);  // the run ends before 5 s

  Image image;
  composite.Draw(200, 100, image);
  EXPECT_EQ(image.width, 200);
  EXPECT_EQ(image.height, 100);
  EXPECT_EQ(image.rgb.size(), 3u * 200 * 100);
}

TEST(RenderTest, RenderingNeverChangesTheSimulation) {
  const Scenario s = Driving(0.5);
  const Scene scene(s);
  Timeseries plain, watched;
  RunScenario(scene, s, &plain);
  {
    const TempDir temp("unchanged");
    const OutputDir out((temp.path() / "out").string(), {"render", false});  // never committed
    RenderSettings settings;
    settings.frames.schedule = {30, 0, 0.5};
    settings.frames.width = 64;
    settings.frames.height = 48;
    settings.frames.view.camera = mj_name2id(scene.model(), mjOBJ_CAMERA, "follow");
    settings.composite = {0.1, 0.4};
    RenderSession render(scene.model(), scene.index(), s.robot.scene, settings, out.staging());
    EXPECT_TRUE(render.picture().has_twin());  // models/scene.visuals.xml
    RunScenario(scene, s, &watched, &render);
    render.Finish();
  }

  // bit for bit
  ASSERT_EQ(plain.rows(), watched.rows());
  ASSERT_EQ(plain.columns(), watched.columns());
  for (size_t r = 0; r < plain.rows(); ++r) {
    for (size_t c = 0; c < plain.columns().size(); ++c) {
      ASSERT_EQ(plain.at(r, c), watched.at(r, c)) << plain.columns()[c] << " row " << r;
    }
  }
}

// models/scene.xml has a picture twin, models/scene.visuals.xml: pictures draw its meshes at the
// physics state, every body where the physics model puts it, and they differ from the capsules'
TEST(RenderTest, PicturesDrawTheScenesTwinAtThePhysicsState) {
  const Scenario s = Driving(0.1);
  const Scene scene(s);
  // the start, the base turned and driven off, the arm's shoulder and elbow moved
  const testing::DataPtr start = testing::StartState(scene.model(), scene, s);
  const SceneIndex& x = scene.index();
  start->qpos[x.base_qpos[0]] += 0.3;
  start->qpos[x.base_qpos[2]] += 0.4;
  start->qpos[x.arm_qpos[1]] += 0.5;
  start->qpos[x.arm_qpos[2]] -= 0.3;
  mj_forward(scene.model(), start.get());
  const mjData* state = start.get();

  PictureModel picture(scene.model(), s.robot.scene);
  ASSERT_TRUE(picture.has_twin());
  EXPECT_EQ(fs::path(picture.twin_path()).filename(), "scene.visuals.xml");
  const mjModel* twin = picture.model();
  EXPECT_GT(twin->ngeom, scene.model()->ngeom + 20);  // the UR5e's 20 meshes, the base's look
  EXPECT_EQ(scene.model()->nmesh, 0);                 // the physics never loads them

  // the bodies of the twin where the physics model's kinematics put them, bit for bit
  const mjData* drawn = picture.Sync(state);
  testing::DataPtr physics(mj_makeData(scene.model()));
  mj_copyData(physics.get(), scene.model(), state);
  mj_kinematics(scene.model(), physics.get());
  EXPECT_EQ(drawn->time, state->time);
  for (int i = 0; i < 3 * twin->nbody; ++i) ASSERT_EQ(drawn->xpos[i], physics->xpos[i]) << i;
  for (int i = 0; i < 9 * twin->nbody; ++i) ASSERT_EQ(drawn->xmat[i], physics->xmat[i]) << i;

  // the close-up of the meshes is not the close-up of the capsules
  CameraView closeup;
  closeup.camera = mj_name2id(scene.model(), mjOBJ_CAMERA, "tool_closeup");
  FrameRenderer meshes(twin, 160, 120), capsules(scene.model(), 160, 120);
  meshes.SetView(closeup);
  capsules.SetView(closeup);
  const Image a = Picture(meshes, picture.Sync(state)), b = Picture(capsules, state);
  EXPECT_GT(Compare(a, b).pixels, a.width * a.height / 20);
}

// no twin beside the scene: the physics model is drawn
TEST(RenderTest, WithoutATwinThePhysicsModelIsDrawn) {
  const Scenario s = Driving(0.1);
  const Scene scene(s);
  EXPECT_EQ(PictureModel::TwinPath("/a/b/scene.xml"), "/a/b/scene.visuals.xml");
  EXPECT_EQ(PictureModel::TwinPath("scene"), "");
  const PictureModel picture(scene.model(), "/nonexistent/scene.xml");
  EXPECT_FALSE(picture.has_twin());
  EXPECT_EQ(picture.model(), scene.model());
}

}  // namespace
}  // namespace mmbench
