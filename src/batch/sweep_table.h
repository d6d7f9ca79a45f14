// The tables of a sweep, one markdown and one CSV file per axis: for each headline metric, rows =
// the axis's values (after the other axes' values, when there are others), columns = the
// controllers, cells = mean ± std over the seeds of the runs that ended ok. A run that diverged
// or failed is counted in its cell, never averaged into it.
#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mmbench {

// The number of combinations of the axes' values (one list per axis, none empty).
size_t GridSize(const std::vector<std::vector<std::string>>& axes);

// Combination `k` (0 <= k < GridSize) of the values of `axes` axes, the last axis fastest, where
// values_of(a) gives axis a's values: made from `k` alone, so that a grid of any size is never
// held.
template <class ValuesOf>
std::vector<std::string> GridPoint(size_t axes, const ValuesOf& values_of, size_t k) {
  std::vector<std::string> point(axes);
  for (size_t a = axes; a-- > 0;) {
    const std::vector<std::string>& values = values_of(a);
    point[a] = values[k % values.size()];
    k /= values.size();
  }
  return point;
}
std::vector<std::string> GridPoint(const std::vector<std::vector<std::string>>& axes, size_t k);

// The tables, built one run at a time: what a run adds is its cell's counts and headline values.
class SweepTables {
 public:
  // `sweep`: the canonical sweep (sweep.json's "sweep")
  explicit SweepTables(const nlohmann::json& sweep);
  ~SweepTables();

  // a run's record (runs/*/metrics.json), in run order
  void Add(const nlohmann::json& run);

  // Writes each table into `folder`, row by row (atomically, record/write_file.h); `provenance`:
  // the line that ends each table (software versions and the sweep's hash). The same records
  // give the same bytes. Returns the files' names, in the order written.
  std::vector<std::string> Write(const std::string& folder, const std::string& provenance) const;

 private:
  struct Cells;
  nlohmann::json sweep_;
  std::unique_ptr<Cells> cells_;
};

}  // namespace mmbench
