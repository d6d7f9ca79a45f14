// The render options that run (with --render) and render share: --fps, --size, --camera,
// --from, --to, --composite; their checks against the scene and the scenario.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "config/problems.h"
#include "render/render_session.h"
#include "scenario/scenario.h"
#include "scene/scene.h"

namespace mmbench {

// The render options as given on the command line, before ResolveRenderOptions checks them.
struct RenderOptions {
  bool enabled = false;           // run: --render; render: always
  double fps = 30.0;              // frames per simulated second
  std::string size = "1280x720";  // WIDTHxHEIGHT in pixels
  std::string camera = "side";    // a camera of the scene
  std::optional<double> from;     // time of the first frame (s); default 0
  std::optional<double> to;       // end of the frames (s); default the scenario's duration
  std::vector<double> composite;  // instants of composite.png (s)
  // without --composite, this many round instants evenly spaced over the frames
  // (CompositeInstants; 0: no composite)
  int default_composite = 0;
};

// The options as one line, e.g. "fps=30 size=1280x720 camera=side from=0 to=end composite=4":
// what the pictures of a resumed ablation must have been made with.
std::string RenderIdentity(const RenderOptions& o);

// Registers the options on `cmd`, storing into `o`; with `enable`, each needs that flag.
void AddRenderOptions(CLI::App* cmd, RenderOptions& o, CLI::Option* enable = nullptr);

// The camera named `name` of `m`; -1 and a problem naming --camera (with the model's cameras)
// otherwise.
int ResolveCamera(const std::string& name, const mjModel* m, Problems& problems);

// WIDTHxHEIGHT within the off-screen buffer of `m` into width and height; a problem naming --size
// otherwise.
void ResolveSize(const std::string& size, const mjModel* m, int& width, int& height,
                 Problems& problems);

// The settings of `o` for a run of `scenario` on `scene`. Every fault is reported at once in one
// InputError, each naming its option.
RenderSettings ResolveRenderOptions(const RenderOptions& o, const Scene& scene,
                                    const Scenario& scenario);

// The rendering of a run into the folder `dir` when `o` enables it, else nullptr. Throws
// InputError for bad options.
std::unique_ptr<RenderSession> MakeRenderSession(const RenderOptions& o, const Scene& scene,
                                                 const Scenario& scenario, const std::string& dir);

}  // namespace mmbench
