// The figures of a report in reading order, each with a caption that says what it shows: an
// ablation's (scripts/plot_ablation.py) and a run's (scripts/plot_run.py, mmbench render).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace mmbench::report {

namespace fs = std::filesystem;

struct Figure {
  fs::path png;
  std::string caption;  // plain text; empty: the file's path says what it is
};

// The PNGs of an ablation's figures/ with the ablation's `scenarios` (in its order): force
// tracking per scenario, motion tracking per scenario, the RMSE degradation, every seed's RMSE,
// the paired differences, the base's motion per scenario; any other after them, in name order,
// without a caption.
std::vector<Figure> AblationFigures(const std::vector<fs::path>& pngs,
                                    const std::vector<std::string>& scenarios);

// The PNGs of a run's folder: the run's figure (run.png), then its composite (composite.png);
// any other after them, in name order, without a caption.
std::vector<Figure> RunFigures(const std::vector<fs::path>& pngs);

// The PNGs in the order given, without captions.
std::vector<Figure> Uncaptioned(const std::vector<fs::path>& pngs);

}  // namespace mmbench::report
