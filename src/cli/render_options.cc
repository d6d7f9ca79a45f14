#include "cli/render_options.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>

#include "config/problems.h"

namespace mmbench {
namespace {

const Location kCommandLine{"command line", 0, 0};

// `t` as short as it is exact, e.g. "54.999"
std::string Number(double t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", t);
  return text;
}

}  // namespace

std::string RenderIdentity(const RenderOptions& o) {
  const auto exact = [](double x) {  // every digit
    char text[32];
    std::snprintf(text, sizeof(text), "%.17g", x);
    return std::string(text);
  };
  std::string composite = o.composite.empty() ? std::to_string(o.default_composite) : "";
  for (const double t : o.composite) composite += (composite.empty() ? "" : ",") + exact(t);
  return "fps=" + exact(o.fps) + " size=" + o.size + " camera=" + o.camera +
         " from=" + (o.from ? exact(*o.from) : "0") + " to=" + (o.to ? exact(*o.to) : "end") +
         " composite=" + composite;
}

int ResolveCamera(const std::string& name, const mjModel* m, Problems& problems) {
  const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
  if (id >= 0) return id;
  std::vector<std::string> names;
  std::string list;
  for (int i = 0; i < m->ncam; ++i) {
    names.emplace_back(mj_id2name(m, mjOBJ_CAMERA, i));
    list += (i > 0 ? ", " : "") + names.back();
  }
  std::string message = "the scene has no camera '" + name + "'";
  const std::string guess = ClosestMatch(name, names);
  if (!guess.empty()) message += "; did you mean '" + guess + "'?";
  message += names.empty() ? " (it has no cameras)" : " (its cameras: " + list + ")";
  problems.Add(kCommandLine, "--camera", message);
  return -1;
}

void ResolveSize(const std::string& size, const mjModel* m, int& width, int& height,
                 Problems& problems) {
  static const std::regex kSize("([0-9]{1,7})x([0-9]{1,7})");
  std::smatch match;
  if (!std::regex_match(size, match, kSize)) {
    problems.Add(kCommandLine, "--size",
                 "must be WIDTHxHEIGHT in pixels, e.g. 1280x720; got '" + size + "'");
    return;
  }
  width = std::stoi(match[1]);
  height = std::stoi(match[2]);
  const int max_width = m->vis.global.offwidth, max_height = m->vis.global.offheight;
  if (width < 1 || height < 1 || width > max_width || height > max_height) {
    problems.Add(
        kCommandLine, "--size",
        "must be from 1x1 to " + std::to_string(max_width) + "x" + std::to_string(max_height) +
            " (the scene's off-screen buffer, <visual><global offwidth offheight>); got " + size);
  }
}

void AddRenderOptions(CLI::App* cmd, RenderOptions& o, CLI::Option* enable) {
  const std::vector<CLI::Option*> options = {
      cmd->add_option("--fps", o.fps, "frames per simulated second")->capture_default_str(),
      cmd->add_option("--size", o.size, "frame size WIDTHxHEIGHT in pixels")->capture_default_str(),
      cmd->add_option("--camera", o.camera,
                      "camera of the scene for the frames (models/scene.xml: side, tool_closeup, "
                      "follow)")
          ->capture_default_str(),
      cmd->add_option("--from", o.from, "time of the first frame (s); default 0"),
      cmd->add_option("--to", o.to, "end of the frames (s); default the run's end"),
      cmd->add_option("--composite", o.composite,
                      "instants t0,t1,... (s) of composite.png: the robot at each, earlier ones "
                      "fainter")
          ->delimiter(','),
  };
  if (enable) {
    for (CLI::Option* option : options) option->needs(enable);
  }
}

RenderSettings ResolveRenderOptions(const RenderOptions& o, const Scene& scene, const Scenario& s) {
  const mjModel* m = scene.model();
  Problems problems;
  RenderSettings settings;
  FrameCaptureSettings& frames = settings.frames;
  frames.controller = s.control.controller;
  frames.view.camera = ResolveCamera(o.camera, m, problems);
  ResolveSize(o.size, m, frames.width, frames.height, problems);

  // the states a run shows: one before each physics step, the last at `last`
  const double dt = s.physics.timestep;
  const double last = (std::lround(s.duration / dt) - 1) * dt;
  const std::string within = " s is outside the run: ";

  // the frame times
  FrameSchedule& schedule = frames.schedule;
  schedule.fps = o.fps;
  schedule.from = o.from.value_or(0.0);
  schedule.to = o.to.value_or(s.duration);
  if (!(o.fps > 0.0 && o.fps <= 1.0 / dt)) {
    problems.Add(kCommandLine, "--fps",
                 "must be > 0 and at most one frame per physics step (" + Number(1.0 / dt) +
                     "); got " + Number(o.fps));
  }
  if (!(schedule.from >= 0.0 && schedule.from <= last)) {
    problems.Add(
        kCommandLine, "--from",
        Number(schedule.from) + within + "frames can start from 0 to " + Number(last) + " s");
  }
  if (!(schedule.to > 0.0 && schedule.to <= s.duration)) {
    problems.Add(
        kCommandLine, "--to",
        Number(schedule.to) + within + "frames can end from 0 to " + Number(s.duration) + " s");
  } else if (!(schedule.from < schedule.to)) {
    problems.Add(
        kCommandLine, "--from",
        "must be before --to; got " + Number(schedule.from) + " >= " + Number(schedule.to));
  }

  // the composite's instants
  for (const double t : o.composite) {
    if (!(t >= 0.0 && t <= last)) {
      problems.Add(kCommandLine, "--composite",
                   Number(t) + within + "instants can be from 0 to " + Number(last) + " s");
    }
  }
  settings.composite = o.composite;
  if (o.composite.empty() && o.default_composite > 0 && problems.empty()) {
    // round instants from the first frame to the last state that the frames reach
    settings.composite =
        CompositeInstants(schedule.from, std::min(schedule.to, last), o.default_composite);
  }

  if (!problems.empty()) throw InputError(problems);
  return settings;
}

std::unique_ptr<RenderSession> MakeRenderSession(const RenderOptions& o, const Scene& scene,
                                                 const Scenario& s, const std::string& dir) {
  if (!o.enabled) return nullptr;
  return std::make_unique<RenderSession>(scene.model(), scene.index(), s.robot.scene,
                                         ResolveRenderOptions(o, scene, s), dir);
}

}  // namespace mmbench
