#include "batch/sweep.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "batch/batch.h"
#include "batch/sweep_table.h"
#include "batch/table.h"
#include "config/json_text.h"
#include "config/problems.h"
#include "config/read_file.h"
#include "config/safe_name.h"
#include "config/yaml_reader.h"
#include "config/yaml_writer.h"
#include "record/output_dir.h"
#include "record/write_file.h"
#include "scenario/load.h"
#include "scenario/provenance.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;

// the first problem of a scenario load, as one line
std::string FirstProblem(const InputError& e) {
  const Problem& p = e.problems().list().front();
  return (p.key.empty() ? "" : p.key + ": ") + p.message;
}

// a grid point and seed index as text, sorted by key so that the order of the axes does not
// matter
std::string Coordinates(const std::vector<SweepAxis>& axes, const std::vector<std::string>& values,
                        int seed_index) {
  std::map<std::string, std::string> sorted;
  for (size_t a = 0; a < axes.size(); ++a) sorted[axes[a].key] = values[a];
  std::string text = "seed_index=" + std::to_string(seed_index);
  for (const auto& [key, value] : sorted) text += "\n" + key + "=" + value;
  return text;
}

// the scenario overrides of a grid point (without controller and seed)
std::vector<std::string> PointOverrides(const Sweep& s, const std::vector<std::string>& values) {
  std::vector<std::string> overrides = s.set;
  for (size_t a = 0; a < s.axes.size(); ++a) overrides.push_back(s.axes[a].key + "=" + values[a]);
  return overrides;
}

// the JSON file `path` of the folder `dir`, reached without a link out of it
nlohmann::json ReadJson(const std::string& dir, const std::string& path) {
  std::string why;
  const std::optional<std::string> text = ReadFileBelow(dir, path, &why);
  if (!text) throw InputError({path, 0, 0}, "", "cannot read: " + why);
  return ParseJson(*text, path);
}

// the sweep.json of `dir`, or null when there is none
nlohmann::json ReadSweepJson(const std::string& dir) {
  const std::string path = dir + "/sweep.json";
  if (!fs::exists(fs::symlink_status(path))) return nullptr;
  nlohmann::json j = ReadJson(dir, path);
  if (!j.contains("hash") || !j.contains("sweep")) {
    throw InputError({path, 0, 0}, "", "not a sweep's sweep.json");
  }
  return j;
}

// Stages the output folder `dir` of a sweep: a folder of the same sweep there is resumed (its
// runs carried over), one of another sweep is refused unless `force`
OutputDir ClaimDir(const std::string& dir, const nlohmann::json& sweep_json,
                   const std::string& command, bool force) {
  const nlohmann::json old = ReadSweepJson(dir);
  const bool same = !old.is_null() && old.at("hash") == sweep_json.at("hash");
  if (!old.is_null() && !same && !force) {
    throw InputError({dir + "/sweep.json", 0, 0}, "hash",
                     "this directory holds another sweep (hash " +
                         old.at("hash").get<std::string>() + ", this one " +
                         sweep_json.at("hash").get<std::string>() +
                         "): the sweep file or its base scenario changed; use a new output "
                         "directory, or pass --force to replace it");
  }
  const std::string identity = "sweep " + sweep_json.at("hash").get<std::string>();
  return OutputDir(dir, {command, force, identity, same && !force});
}

// every numeric leaf of `j` as "a.b" or "a.b.0" -> value, in document order
void Flatten(const nlohmann::json& j, const std::string& prefix,
             std::vector<std::pair<std::string, double>>* out) {
  if (j.is_number()) {
    out->emplace_back(prefix, j.get<double>());
  } else if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      Flatten(value, prefix.empty() ? key : prefix + "." + key, out);
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) Flatten(j[i], prefix + "." + std::to_string(i), out);
  }
}

// the grid, controllers and seeds of sweep.json's sweep, from which its runs are made
Sweep SweepOf(const nlohmann::json& canonical) {
  Sweep s;
  s.controllers = canonical.at("controllers").get<std::vector<std::string>>();
  s.seeds = canonical.at("seeds");
  s.seed = canonical.at("seed");
  for (const nlohmann::json& a : canonical.at("axes"))
    s.axes.push_back({a.at("key"), a.at("values")});
  return s;
}

// the record of a run present in `dir`, without its wall-clock figures (the summaries depend on
// nothing but the runs)
nlohmann::json RunRecord(const std::string& dir, const std::string& path) {
  nlohmann::json run = ReadJson(dir, path);
  run.erase("timing");
  return run;
}

// summary.json, summary.csv and tables/ of `dir` from every run's metrics.json present, streamed:
// each record read once, its part of summary.json and its CSV row written to scratch files that
// follow the heads once the counts and the columns are known
void WriteSummaries(const std::string& dir) {
  const nlohmann::json sweep_json = ReadSweepJson(dir);
  const nlohmann::json& sweep = sweep_json.at("sweep");
  const Sweep runs = SweepOf(sweep);
  std::vector<std::string> axes;
  for (const nlohmann::json& a : sweep.at("axes")) axes.push_back(a.at("key"));

  // summary.csv's columns: the union of the numeric metrics, in order of first appearance; a row
  // has those known when it is written, the ones that appear later left empty (a row's length
  // and its columns are kept: a quoted field may hold a line break)
  int failed = 0, degraded = 0;
  std::vector<std::string> columns;
  std::set<std::string> known;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> rows_written;  // (length, columns)
  SweepTables tables(sweep);
  ScratchFile json_runs(dir + "/summary.json"), csv_rows(dir + "/summary.csv");
  const size_t total = SweepRunCount(runs);
  for (size_t i = 0; i < total; ++i) {
    const std::string record = dir + "/runs/" + SweepRunAt(runs, i).id + "/metrics.json";
    if (!fs::exists(record)) continue;
    const nlohmann::json r = RunRecord(dir, record);
    failed += r.at("status") == "failed" || r.at("status") == "diverged";
    degraded += r.at("status") == "degraded";
    std::vector<std::pair<std::string, double>> flat;
    if (r.contains("metrics")) Flatten(r.at("metrics"), "", &flat);
    for (const auto& [key, value] : flat) {
      if (known.insert(key).second) columns.push_back(key);
    }
    tables.Add(r);

    // the record as summary.json's "runs" holds it: two spaces deeper
    std::string text = r.dump(1);
    for (size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 3)) {
      text.insert(at + 1, "  ");
    }
    json_runs.Write((rows_written.empty() ? "\n  " : ",\n  ") + text);

    const std::map<std::string, double> values(flat.begin(), flat.end());
    std::ostringstream row;
    row << r.at("index").get<size_t>() << ',' << r.at("id").get<std::string>() << ','
        << CsvField(r.at("controller")) << ',' << r.at("seed_index").get<int>() << ','
        << r.at("seed").get<std::uint64_t>();
    for (const std::string& a : axes) row << ',' << CsvField(r.at("axes").at(a));
    row << ',' << r.at("status").get<std::string>() << ','
        << CsvField(r.value("reason", std::string()));
    for (const std::string& c : columns) {
      row << ',';
      const auto it = values.find(c);
      if (it != values.end()) row << FormatDouble(it->second);
    }
    const std::string row_text = row.str();
    csv_rows.Write(row_text);
    rows_written.emplace_back(row_text.size(), columns.size());
  }
  const size_t done = rows_written.size();

  // summary.json: its "runs" where the rest of it has an empty list
  const nlohmann::json head = {{"provenance", SoftwareJson()},
                               {"sweep", sweep.at("name")},
                               {"hash", sweep_json.at("hash")},
                               {"total", sweep_json.at("total")},
                               {"done", done},
                               {"failed", failed},
                               {"degraded", degraded},
                               {"runs", nlohmann::json::array()}};
  const std::string head_text = head.dump(1) + "\n";
  const std::string runs_key = "\n \"runs\": ";
  const size_t split = head_text.find(runs_key) + runs_key.size();
  AtomicFile json(dir + "/summary.json");
  json.Write(head_text.substr(0, split) + (done ? "[" : "[]"));
  std::istream& json_text = json_runs.Read();
  std::string chunk(1 << 16, '\0');
  while (json_text.read(chunk.data(), static_cast<std::streamsize>(chunk.size())) ||
         json_text.gcount() > 0) {
    json.Write(chunk.substr(0, static_cast<size_t>(json_text.gcount())));
  }
  if (json_text.bad())
    throw std::runtime_error("cannot read back the runs of " + dir + "/summary.json");
  json.Write((done ? "\n ]" : "") + head_text.substr(split + 2));

  AtomicFile csv(dir + "/summary.csv");
  std::string text = "index,id,controller,seed_index,seed";
  for (const std::string& a : axes) text += ',' + CsvField(a);
  text += ",status,reason";
  for (const std::string& c : columns) text += ',' + c;
  text += '\n';
  std::istream& rows = csv_rows.Read();
  for (const auto& [length, row_columns] : rows_written) {
    std::string row(length, '\0');
    if (!rows.read(row.data(), length)) {
      throw std::runtime_error("cannot read back the rows of " + dir + "/summary.csv");
    }
    text += row + std::string(columns.size() - row_columns, ',') + '\n';
    if (text.size() >= chunk.size()) {
      csv.Write(text);
      text.clear();
    }
  }
  const std::string provenance =
      SoftwareLine() + "; sweep hash " + sweep_json.at("hash").get<std::string>();
  csv.Write(text + "# " + provenance + '\n');
  json.Commit();
  csv.Commit();
  tables.Write(dir + "/tables", provenance);
}

// what sweep.json holds
nlohmann::json SweepJson(const Sweep& s, size_t total) {
  return {
      {"provenance", SoftwareJson()}, {"hash", s.hash}, {"total", total}, {"sweep", s.canonical}};
}

}  // namespace

Sweep LoadSweep(const std::string& path) {
  ReadContext ctx;
  SweepConfig c;
  ReadConfigFile(path, "sweep file", &ctx, &c);

  // the required keys and the shape of each axis
  for (const char* key : {"name", "scenario", "controllers", "axes"}) {
    if (!ctx.located.count(key)) ctx.problems.Add({path, 0, 0}, key, "is required");
  }
  if (ctx.located.count("controllers") && c.controllers.empty()) {
    ctx.problems.Add(LocationOf(ctx, "controllers"), "controllers", "needs at least 1 controller");
  }
  if (ctx.located.count("axes") && c.axes.empty()) {
    ctx.problems.Add(LocationOf(ctx, "axes"), "axes", "needs at least 1 axis");
  }
  Sweep s;
  s.name = c.name;
  s.controllers = c.controllers;
  s.seeds = c.seeds;
  s.seed = c.seed;
  s.set = c.set;
  // the number of runs, counted before a range's values are made: saturating at one over the
  // limit, so that no product overflows; a factor that is itself a problem (no controllers, seeds
  // or steps out of range) counts as at least 1, so that it never lets the other axes grow unbounded
  const auto times = [](size_t a, size_t b) {
    b = std::max<size_t>(b, 1);
    return a > kMaxSweepRuns / b ? size_t{kMaxSweepRuns} + 1 : a * b;
  };
  size_t runs = times(std::max<size_t>(c.controllers.size(), 1),
                      static_cast<size_t>(std::max(0, c.seeds)));
  std::set<std::string> keys;
  for (size_t i = 0; i < c.axes.size(); ++i) {
    const std::string item = "axes[" + std::to_string(i) + "]";
    const SweepAxisConfig& a = c.axes[i];
    const bool listed = ctx.located.count(item + ".values") > 0;
    const bool ranged = ctx.located.count(item + ".range") > 0;
    SweepAxis axis{a.key, a.values};
    if (a.key.empty()) {
      ctx.problems.Add(LocationOf(ctx, item), item + ".key", "is required");
    } else if (a.key == "seed" || a.key == "control.controller") {
      ctx.problems.Add(LocationOf(ctx, item + ".key"), item + ".key",
                       "'" + a.key + "' is set by the sweep itself (seeds, controllers)");
    } else if (!keys.insert(a.key).second) {
      ctx.problems.Add(LocationOf(ctx, item + ".key"), item + ".key",
                       "'" + a.key + "' is already an axis");
    }
    if (listed == ranged) {
      ctx.problems.Add(LocationOf(ctx, item), item, "needs either values or range");
    } else if (listed && a.values.empty()) {
      ctx.problems.Add(LocationOf(ctx, item + ".values"), item + ".values",
                       "needs at least 1 value");
    } else if (ranged) {
      for (const char* part : {"from", "to", "steps"}) {
        const std::string key = item + ".range." + part;
        if (!ctx.located.count(key))
          ctx.problems.Add(LocationOf(ctx, item + ".range"), key, "is required");
      }
      runs = times(runs, static_cast<size_t>(std::max(0, a.range.steps)));
      for (int k = 0; runs <= kMaxSweepRuns && k < a.range.steps; ++k) {
        const double t = a.range.steps == 1 ? 0.0 : double(k) / (a.range.steps - 1);
        axis.values.push_back(FormatDouble(a.range.from + t * (a.range.to - a.range.from)));
      }
    }
    if (!ranged) runs = times(runs, a.values.size());
    s.axes.push_back(std::move(axis));
  }
  if (runs > kMaxSweepRuns && ctx.located.count("axes")) {
    ctx.problems.Add(LocationOf(ctx, "axes"), "axes",
                     "the grid's points x controllers x seeds exceed " +
                         std::to_string(kMaxSweepRuns) + " runs; split the sweep");
  }
  if (!ctx.problems.empty()) throw InputError(ctx.problems);

  // the base scenario, the overrides, every controller and every axis value must load
  const fs::path dir = fs::path(path).parent_path();
  s.scenario_file = fs::path(c.scenario).is_absolute()
                        ? c.scenario
                        : (dir.empty() ? fs::path(c.scenario) : dir / c.scenario).string();
  std::optional<ScenarioFile> base;
  try {
    base.emplace(s.scenario_file);
    base->Load(s.set);
  } catch (const InputError& e) {
    const std::string key = ctx.located.count("set") ? "set" : "scenario";
    ctx.problems.Add(LocationOf(ctx, key), key, FirstProblem(e));
    throw InputError(ctx.problems);
  }
  for (const std::string& id : s.controllers) {
    std::vector<std::string> overrides = s.set;
    overrides.push_back("control.controller=" + id);
    try {
      base->Load(overrides);
    } catch (const InputError& e) {
      ctx.problems.Add(LocationOf(ctx, "controllers"), "controllers", FirstProblem(e));
    }
  }
  for (size_t i = 0; i < s.axes.size(); ++i) {
    const std::string item = "axes[" + std::to_string(i) + "]";
    for (const std::string& value : s.axes[i].values) {
      std::vector<std::string> overrides = s.set;
      overrides.push_back(s.axes[i].key + "=" + value);
      try {
        base->Load(overrides);
      } catch (const InputError& e) {
        ctx.problems.Add(LocationOf(ctx, item), item,
                         s.axes[i].key + "=" + value + " does not load: " + FirstProblem(e));
        break;
      }
    }
  }
  if (!ctx.problems.empty()) throw InputError(ctx.problems);

  // the canonical content: the sweep normalised, with the base scenario's text in the hash
  nlohmann::json axes = nlohmann::json::array();
  for (const SweepAxis& a : s.axes) axes.push_back({{"key", a.key}, {"values", a.values}});
  s.canonical = {{"name", s.name},   {"scenario", c.scenario}, {"controllers", s.controllers},
                 {"seeds", s.seeds}, {"seed", s.seed},         {"set", s.set},
                 {"axes", axes}};
  s.hash = Hex(Fnv1a64(s.canonical.dump() + "\n" + ReadFileText(s.scenario_file).value_or("")));
  return s;
}

bool IsSweepFile(const std::string& path) {
  return ParseYaml(ReadInputFile(path, "scenario or sweep file"), path)["axes"].IsDefined();
}

std::uint64_t DeriveSeed(std::uint64_t sweep_seed, const std::vector<SweepAxis>& axes,
                         const std::vector<std::string>& values, int seed_index) {
  return Fnv1a64("sweep_seed=" + std::to_string(sweep_seed) + "\n" +
                 Coordinates(axes, values, seed_index));
}

size_t SweepRunCount(const Sweep& s) {
  size_t points = 1;
  for (const SweepAxis& a : s.axes) points *= a.values.size();
  return points * s.controllers.size() * s.seeds;
}

SweepRun SweepRunAt(const Sweep& s, size_t index) {
  const size_t per_point = s.controllers.size() * s.seeds;
  SweepRun r;
  r.index = index;
  r.point = index / per_point;
  r.values = GridPoint(
      s.axes.size(), [&](size_t a) -> const std::vector<std::string>& { return s.axes[a].values; },
      r.point);
  r.controller = s.controllers[index % per_point / s.seeds];
  r.seed_index = static_cast<int>(index % s.seeds) + 1;
  r.seed = DeriveSeed(s.seed, s.axes, r.values, r.seed_index);
  r.id = SafeName(r.controller) + "_s" + std::to_string(r.seed_index) + "_" +
         Hex(Fnv1a64("controller=" + r.controller + "\n" +
                     Coordinates(s.axes, r.values, r.seed_index)));
  return r;
}

void ParseShard(const std::string& text, int* shard, int* shards) {
  const size_t slash = text.find('/');
  try {
    size_t used_k = 0, used_n = 0;
    *shard = std::stoi(text.substr(0, slash), &used_k);
    *shards = slash == std::string::npos ? 0 : std::stoi(text.substr(slash + 1), &used_n);
    if (used_k == slash && used_n == text.size() - slash - 1 && *shard >= 1 && *shard <= *shards) {
      return;
    }
  } catch (const std::logic_error&) {
  }
  throw InputError({"command line (--shard)", 0, 0}, "",
                   "must be K/N with 1 <= K <= N, got '" + text + "'");
}

SweepReport RunSweep(const SweepOptions& o) {
  const Sweep sweep = LoadSweep(o.file);
  const size_t total = SweepRunCount(sweep);
  const nlohmann::json sweep_json = SweepJson(sweep, total);
  OutputDir out = ClaimDir(o.out, sweep_json, "sweep", o.force);
  const std::string dir = out.staging();
  if (!fs::exists(dir + "/sweep.json")) {
    WriteFileAtomic(dir + "/sweep.json", sweep_json.dump(1) + "\n");
  }

  // this shard's runs that are not finished yet, one shared scenario per grid point
  SweepReport report;
  std::vector<size_t> todo;  // by index
  for (size_t i = o.shard - 1; i < total; i += o.shards) {
    ++report.total;
    const std::string run_dir = dir + "/runs/" + SweepRunAt(sweep, i).id;
    if (FinishedRun(run_dir + "/metrics.json", "metrics")) {
      ++report.skipped;
    } else {
      fs::remove_all(run_dir);  // what an interrupted run may have left: a temporary file
      todo.push_back(i);
    }
  }
  // one scene per grid point; a run's scenario is its point's with its controller and seed
  const size_t runs_per_point = sweep.controllers.size() * sweep.seeds;  // consecutive runs
  BatchPlan plan;
  plan.runs = todo.size();
  plan.scenes = total / runs_per_point;
  plan.scene_of = [&](size_t i) { return static_cast<int>(todo[i] / runs_per_point); };
  const ScenarioFile base(sweep.scenario_file);
  plan.scene = [&](int point) {
    return base.Load(PointOverrides(sweep, SweepRunAt(sweep, point * runs_per_point).values));
  };
  plan.spec = [&](size_t i, const Scenario& point) {
    const SweepRun r = SweepRunAt(sweep, todo[i]);
    RunSpec spec;
    spec.scenario = point;
    spec.scenario.control.controller = r.controller;
    spec.scenario.seed = r.seed;
    return spec;
  };

  // each run's record, written atomically as it ends; its scenario's hash filled into the dump
  // of the base scenario's at the keys that differ between the runs
  std::vector<std::string> varied = {"control.controller", "seed"};
  for (const SweepAxis& a : sweep.axes) varied.push_back(a.key);
  const ScenarioHashes hashes(base.Load(sweep.set), varied);
  std::atomic<int> failed{0};
  const RunDone write = [&](size_t i, const RunSpec& spec, const RunOutcome& outcome,
                            const Timeseries&) {
    const SweepRun r = SweepRunAt(sweep, todo[i]);
    nlohmann::json record = {
        {"index", r.index},           {"id", r.id},     {"controller", r.controller},
        {"seed_index", r.seed_index}, {"seed", r.seed}, {"axes", nlohmann::json::object()}};
    for (size_t a = 0; a < sweep.axes.size(); ++a) record["axes"][sweep.axes[a].key] = r.values[a];
    if (outcome.failure) {
      record["status"] = "failed";
      try {
        std::rethrow_exception(outcome.failure);
      } catch (const std::exception& e) {
        record["reason"] = e.what();
      } catch (...) {
        record["reason"] = "unknown exception";
      }
    } else {
      record["status"] = outcome.metrics.status.state;
      if (!outcome.metrics.status.ok()) record["reason"] = outcome.metrics.status.reason;
      record["metrics"] = ToJson(outcome.metrics);
      record["provenance"] = ProvenanceJson(hashes.Of(spec.scenario));
      record["timing"] = {{"wall_seconds", outcome.wall_seconds},
                          {"realtime_factor", outcome.metrics.realtime_factor}};
    }
    failed += outcome.failure || outcome.metrics.status.stopped();
    WriteFileAtomic(dir + "/runs/" + r.id + "/metrics.json", record.dump(1) + "\n");
  };
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  const std::string label =
      "sweep " + sweep.name +
      (report.skipped ? " (" + std::to_string(report.skipped) + " already done)" : "");
  RunBatch(plan, jobs, write, StderrProgress(label, report.skipped));
  report.ran = static_cast<int>(todo.size());
  report.failed = failed;
  WriteSummaries(dir);
  out.Commit();
  return report;
}

void MergeSweeps(const std::vector<std::string>& dirs, const std::string& out, bool force) {
  if (dirs.empty()) throw InputError({"command line", 0, 0}, "", "merge needs sweep directories");
  // every input must be of one sweep
  std::vector<nlohmann::json> sweeps;
  for (const std::string& dir : dirs) {
    nlohmann::json j = ReadSweepJson(dir);
    if (j.is_null()) throw InputError({dir, 0, 0}, "", "not a sweep's output (no sweep.json)");
    if (!sweeps.empty() && j.at("hash") != sweeps.front().at("hash")) {
      throw InputError({dir + "/sweep.json", 0, 0}, "hash",
                       "of another sweep than " + dirs.front() + " (hash " +
                           j.at("hash").get<std::string>() + ", not " +
                           sweeps.front().at("hash").get<std::string>() + ")");
    }
    sweeps.push_back(std::move(j));
  }
  OutputDir staged = ClaimDir(out, sweeps.front(), "merge", force);
  const std::string into = staged.staging();
  if (!fs::exists(into + "/sweep.json")) {
    WriteFileAtomic(into + "/sweep.json", sweeps.front().dump(1) + "\n");
  }

  // the finished runs of every input, each copied whole; nothing reached through a link out of
  // the input is read
  for (const std::string& dir : dirs) {
    if (!fs::is_directory(fs::symlink_status(dir + "/runs"))) continue;
    for (const fs::directory_entry& e : fs::directory_iterator(dir + "/runs")) {
      const fs::path metrics = e.path() / "metrics.json";
      if (!fs::exists(fs::symlink_status(metrics))) continue;
      std::string why;
      const std::optional<std::string> text = ReadFileBelow(dir, metrics.string(), &why);
      if (!text) throw InputError({metrics.string(), 0, 0}, "", "cannot read: " + why);
      WriteFileAtomic(into + "/runs/" + e.path().filename().string() + "/metrics.json", *text);
    }
  }
  WriteSummaries(into);
  staged.Commit();
}

}  // namespace mmbench
