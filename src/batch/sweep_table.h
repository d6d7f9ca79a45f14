// The tables of a sweep, one markdown and one CSV file per axis: for each headline metric, rows =
// the axis's values (after the other axes' values, when there are others), columns = the
// controllers, cells = mean ± std over the seeds of the runs that ended ok. A run that diverged
// or failed is counted in its cell, never averaged into it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mmbench {

struct TableFile {
  std::string name;  // relative to the tables folder, e.g. "wall.stiffness.md"
  std::string text;
};

// Every combination of the axes' values (one list per axis, none empty), the last axis fastest.
std::vector<std::vector<std::string>> GridPoints(const std::vector<std::vector<std::string>>& axes);

// `sweep`: the canonical sweep (sweep.json's "sweep"); `runs`: the records of the runs present
// (runs/*/metrics.json), in run order; `provenance`: the line that ends each table (software
// versions and the sweep's hash). The same records give the same bytes.
std::vector<TableFile> SweepTables(const nlohmann::json& sweep,
                                   const std::vector<nlohmann::json>& runs,
                                   const std::string& provenance);

}  // namespace mmbench
