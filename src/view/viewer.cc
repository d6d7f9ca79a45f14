#include "view/viewer.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <vector>

#include "render/force_plot.h"
#include "render/overlay.h"
#include "render/png_writer.h"
#include "view/controls.h"
#include "view/window.h"
#include "view/window_scene.h"

namespace mmbench {
namespace {

volatile std::sig_atomic_t interrupted = 0;
void Interrupt(int) { interrupted = 1; }

using Clock = std::chrono::steady_clock;

// the window's input: keys queued as commands, the mouse on the camera
class Input : public InputHandler {
 public:
  explicit Input(WindowScene& picture) : picture_(picture) {}
  void OnKey(int key, int mods) override { commands.push_back(CommandOf(key, mods)); }
  void OnDrag(int button, bool shift, double dx, double dy) override {
    int action = mjMOUSE_ZOOM;
    if (button == GLFW_MOUSE_BUTTON_LEFT) action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
    if (button == GLFW_MOUSE_BUTTON_RIGHT) action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
    picture_.MoveCamera(action, dx, dy);
  }
  void OnScroll(double dy) override { picture_.MoveCamera(mjMOUSE_ZOOM, 0.0, -0.05 * dy); }

  std::vector<Command> commands;

 private:
  WindowScene& picture_;
};

// the clock of the playback and what the keys do to it
struct PlayState {
  double target = 0.0;  // the simulated time to show (s)
  double speed = 1.0;
  bool paused = false;
  bool help = false;
  bool plot = true;
};

// carries out `c` on the playback, the clock and the picture; false for kQuit
bool Apply(Command c, Playback& playback, PlayState& play, WindowScene& picture) {
  const double now = playback.data()->time;
  const auto seek = [&](double t) {
    play.target = std::max(0.0, t);
    playback.Seek(play.target);
    play.target = playback.data()->time;
  };
  switch (c) {
    case Command::kPause:
      play.paused = !play.paused;
      play.target = now;
      break;
    case Command::kStepForward:
      play.paused = true;
      seek(now + 0.5 * playback.step());
      if (playback.data()->time == now && !playback.AtEnd()) seek(now + playback.step());
      break;
    case Command::kStepBack:
      play.paused = true;
      if (playback.CanGoBack()) seek(now - playback.step());
      break;
    case Command::kJumpForward:
      seek(now + 1.0);
      break;
    case Command::kJumpBack:
      if (playback.CanGoBack()) seek(now - 1.0);
      break;
    case Command::kStart:
      if (playback.CanGoBack()) seek(0.0);
      break;
    case Command::kEnd:
      if (playback.CanGoBack()) seek(1e300);
      break;
    case Command::kFaster:
      play.speed = std::min(64.0, 2.0 * play.speed);
      break;
    case Command::kSlower:
      play.speed = std::max(1.0 / 64.0, 0.5 * play.speed);
      break;
    case Command::kRealTime:
      play.speed = 1.0;
      break;
    case Command::kRestart:
      playback.Restart();
      play.target = playback.data()->time;
      break;
    case Command::kNextCamera:
      picture.NextCamera(+1);
      break;
    case Command::kPrevCamera:
      picture.NextCamera(-1);
      break;
    case Command::kTrack:
      picture.ToggleTracking();
      break;
    case Command::kPlot:
      play.plot = !play.plot;
      break;
    case Command::kHelp:
      play.help = !play.help;
      break;
    case Command::kQuit:
      return false;
    case Command::kNone:
      break;
  }
  return true;
}

// "2x", "0.25x", with " (paused)"
std::string SpeedText(const PlayState& play) {
  char text[48];
  std::snprintf(text, sizeof(text), "%gx%s", play.speed, play.paused ? " (paused)" : "");
  return text;
}

}  // namespace

void RunViewer(const Scene& scene, Playback& playback, const ViewerSettings& settings) {
  const mjModel* m = scene.model();
  Window window(settings.width, settings.height, settings.title);
  WindowScene picture(scene, settings.scene_file, settings.height, settings.camera);
  Input input(picture);
  window.SetInput(&input);
  ForcePlot plot(settings.controller);
  const bool screenshot = !settings.screenshot.empty();

  PlayState play;
  play.speed = settings.speed;
  play.target = playback.data()->time;
  interrupted = 0;
  const auto previous_handler = std::signal(SIGINT, Interrupt);

  // the frame rate, and the simulated time while the clock runs
  int frames = 0;
  double simulated = 0.0, running = 0.0;
  const Clock::time_point start = Clock::now();
  Clock::time_point last = start;
  double fps = 0.0;

  bool open = true;
  while (open && !window.ShouldClose() && !interrupted) {
    window.Poll();
    for (Command c : input.commands) open = open && Apply(c, playback, play, picture);
    input.commands.clear();
    if (!open) break;

    // the clock: wall-clock time, or the fixed step of a screenshot run
    const Clock::time_point now = Clock::now();
    const double wall = std::chrono::duration<double>(now - last).count();
    last = now;
    if (!play.paused && !playback.AtEnd()) {
      const double before = playback.data()->time;
      // a stall (a window drag, a breakpoint) is not caught up on
      play.target += play.speed * (screenshot ? kScreenshotStep : std::min(wall, 0.25));
      playback.Seek(play.target);
      simulated += playback.data()->time - before;
      running += wall;
    }

    // the picture, its overlay and the plot
    const mjData* d = playback.data();
    const TaskReference& reference = playback.reference();
    int width = 0, height = 0;
    window.FramebufferSize(width, height);
    const mjrRect viewport{0, 0, width, height};
    picture.SetState(d, playback.wall_force());
    picture.Render(viewport);
    OverlayText text = FrameOverlay(m, scene.index(), d, reference, settings.controller);
    text.labels += "\nwall force\nspeed\ncamera";
    char force[32];
    std::snprintf(force, sizeof(force), "%.2f N", playback.wall_force());
    text.values += std::string("\n") + force + "\n" + SpeedText(play) + "\n" + picture.CameraName();
    if (!screenshot) {  // wall-clock numbers would make a screenshot differ from run to run
      char rate[32];
      std::snprintf(rate, sizeof(rate), "%.0f frames/s", fps);
      text.labels += "\nframe rate";
      text.values += std::string("\n") + rate;
    }
    const mjrContext& gl = picture.gl();
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, text.labels.c_str(), text.values.c_str(),
                &gl);
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, viewport, playback.Status().c_str(), nullptr, &gl);
    if (play.help) {
      const KeyHelp help = Help();
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, help.keys.c_str(),
                  help.actions.c_str(), &gl);
    } else {
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, "H: keys", nullptr, &gl);
    }
    plot.Add(d->time, reference.f(1), MeasuredNormalForce(m, scene.index(), d));
    if (play.plot) {
      plot.Draw(ForcePlotViewport(width, height), gl);
    }

    ++frames;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    fps = elapsed > 0.0 ? frames / elapsed : 0.0;
    if (screenshot && frames >= settings.frames) {
      Image image;
      picture.ReadPixels(viewport, image);
      WritePng(settings.screenshot, image);
      break;
    }
    window.Swap();
  }
  std::signal(SIGINT, previous_handler);

  const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
  std::fprintf(stderr,
               "mmbench view: %d frames in %.2f s (%.1f frames/s); %.3f simulated s in %.2f s "
               "running (%.2fx real time)%s\n",
               frames, elapsed, elapsed > 0 ? frames / elapsed : 0.0, simulated, running,
               running > 0 ? simulated / running : 0.0,
               screenshot ? ("; wrote " + settings.screenshot).c_str() : "");
}

}  // namespace mmbench
