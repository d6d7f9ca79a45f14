#include "batch/ablation.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <thread>

#include "batch/batch.h"
#include "batch/paired.h"
#include "batch/table.h"
#include "config/data_dir.h"
#include "config/fragment.h"
#include "config/hash.h"
#include "config/json_text.h"
#include "config/problems.h"
#include "config/read_file.h"
#include "config/safe_name.h"
#include "controllers/registry.h"
#include "record/output_dir.h"
#include "record/write_file.h"
#include "scenario/load.h"
#include "scenario/provenance.h"

namespace mmbench {
namespace {

// C4, C3, C2, C1 first (the paper's rows), then the others in the order given
std::vector<std::string> TableOrder(const std::vector<std::string>& ids) {
  std::vector<std::string> order;
  for (const char* paper : {"C4", "C3", "C2", "C1"}) {
    if (std::find(ids.begin(), ids.end(), paper) != ids.end()) order.emplace_back(paper);
  }
  for (const std::string& id : ids) {
    if (std::find(order.begin(), order.end(), id) == order.end()) order.push_back(id);
  }
  return order;
}

// What an interrupted ablation must have been to be resumed: the mmbench build, every run's
// resolved scenario and folder, and the time series kept, as 16 hex digits of their hash.
std::string Identity(const std::vector<RunSpec>& specs, const std::string& timeseries,
                     const AblationWatch* watch) {
  std::string text = SoftwareLine() + "\ntimeseries=" + timeseries + "\n";
  if (watch) text += "watch=" + watch->Identity() + "\n";
  for (const RunSpec& spec : specs) text += spec.dir + "\n" + ResolvedYaml(spec.scenario);
  return "ablation " + Hex(Fnv1a64(text));
}

// a column of the table: a controller, or a variant's label with its controller and values
struct Column {
  std::string id;
  std::vector<std::string> sets;
};

// the variant "LABEL=FILE" as a column; throws InputError naming --variant
std::pair<std::string, Column> Variant(const std::string& variant,
                                       const std::vector<std::string>& taken) {
  const Location where{"command line (--variant " + variant + ")", 0, 0};
  const size_t eq = variant.find('=');
  const std::string label = variant.substr(0, eq);
  if (eq == std::string::npos || !IsSafeName(label)) {
    throw InputError(where, "", "a variant is LABEL=FILE, LABEL a safe name (A-Z a-z 0-9 _ . -)");
  }
  if (std::count(taken.begin(), taken.end(), label)) {
    throw InputError(where, "", "'" + label + "' names a controller or variant already");
  }
  Column column;
  column.sets = FragmentOverrides(variant.substr(eq + 1));
  for (const std::string& set : column.sets) {
    if (set.rfind("control.controller=", 0) == 0) column.id = set.substr(set.find('=') + 1);
  }
  if (column.id.empty()) throw InputError(where, "", "its fragment names no control.controller");
  return {label, column};
}

std::string ProvenanceLine(const std::string& software, const std::vector<std::string>& names,
                           const std::vector<std::string>& hashes) {
  std::string line = software + "; scenario hashes:";
  for (size_t i = 0; i < names.size() && i < hashes.size(); ++i) {
    line += (i ? ", " : " ") + names[i] + " " + hashes[i];
  }
  return line;
}

}  // namespace

std::vector<std::string> PaperScenarios() {
  const std::string dir = DataDir() + "/scenarios/paper/";
  return {dir + "low_dynamic.yaml", dir + "high_dynamic.yaml"};
}

Ablation RunAblation(const AblationOptions& o) {
  if (o.seeds < 1) throw InputError({"command line (--seeds)", 0, 0}, "", "needs at least 1 seed");
  if (o.timeseries != "none" && o.timeseries != "first" && o.timeseries != "all") {
    throw InputError({"command line (--timeseries)", 0, 0}, "", "must be none, first or all");
  }
  const std::vector<std::string> files =
      o.scenario_files.empty() ? PaperScenarios() : o.scenario_files;
  if (o.seeds > kMaxAblationRuns / std::max<size_t>(1, files.size() * o.controllers.size())) {
    throw InputError({"command line (--seeds)", 0, 0}, "",
                     std::to_string(files.size()) + " scenarios x " +
                         std::to_string(o.controllers.size()) + " controllers x " +
                         std::to_string(o.seeds) + " seeds exceed " +
                         std::to_string(kMaxAblationRuns) + " runs; run fewer");
  }

  // every scenario and every controller id is checked before anything runs
  std::vector<Scenario> scenarios;
  for (const std::string& f : files) scenarios.push_back(LoadScenario(f, o.overrides));
  Ablation a;
  for (const Scenario& s : scenarios) {
    if (std::find(a.scenarios.begin(), a.scenarios.end(), s.name) != a.scenarios.end()) {
      throw InputError({"command line", 0, 0}, "", "two scenarios are named '" + s.name + "'");
    }
    a.scenarios.push_back(s.name);
    a.scenario_hashes.push_back(ScenarioHash(s));
  }
  a.provenance = ProvenanceLine(SoftwareLine(), a.scenarios, a.scenario_hashes);
  if (o.watch) {
    for (const Scenario& s : scenarios) o.watch->Check(s);
  }
  std::map<std::string, Column> columns;
  for (const std::string& id : o.controllers) {
    const std::string unknown = Check::OneOf(ControllerIds()).Violation(id);
    if (!unknown.empty()) throw InputError({"command line (--controllers)", 0, 0}, "", unknown);
    columns[id] = {id, {}};
  }
  a.controllers = TableOrder(o.controllers);
  for (const std::string& v : o.variants) {
    std::vector<std::string> taken = ControllerIds();
    taken.insert(taken.end(), a.controllers.begin(), a.controllers.end());
    auto [label, column] = Variant(v, taken);
    columns[label] = std::move(column);
    a.controllers.push_back(label);
  }
  const std::vector<std::string> baselines =
      o.baselines.empty() ? DefaultBaselines(a.controllers) : o.baselines;
  for (const std::string& id : baselines) {
    if (id != kBestBaseline &&
        std::find(a.controllers.begin(), a.controllers.end(), id) == a.controllers.end()) {
      throw InputError({"command line (--baselines)", 0, 0}, "",
                       "'" + id + "' is not among the controllers run");
    }
  }
  std::vector<RunSpec> specs;
  for (size_t i = 0; i < scenarios.size(); ++i) {
    for (const std::string& id : a.controllers) {
      const Column& column = columns.at(id);
      for (int seed = 1; seed <= o.seeds; ++seed) {
        std::vector<std::string> overrides = o.overrides;
        overrides.insert(overrides.end(), column.sets.begin(), column.sets.end());
        overrides.push_back("control.controller=" + column.id);
        overrides.push_back("seed=" + std::to_string(seed));
        RunSpec spec;
        spec.scene = static_cast<int>(i);
        spec.scenario = LoadScenario(files[i], overrides);
        spec.dir = "runs/" + a.scenarios[i] + "/" + id + "/seed_" + std::to_string(seed);
        spec.keep_timeseries = o.timeseries == "all" || (o.timeseries == "first" && seed == 1);
        specs.push_back(std::move(spec));
        a.runs.push_back({a.scenarios[i], id, static_cast<std::uint64_t>(seed), {}, 0.0});
      }
    }
  }

  a.jobs = o.jobs > 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
  OutputDir out(o.out, {"ablation", o.force, Identity(specs, o.timeseries, o.watch.get())});
  // the runs that an interrupted ablation of the same identity finished are kept, not run again;
  // the watched ones (the longest) first
  const auto watched = [&](size_t i) {
    const AblationRun& r = a.runs[i];
    return o.watch && o.watch->Watches(r.scenario, r.controller, r.seed);
  };
  std::vector<size_t> order(specs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_partition(order.begin(), order.end(), watched);
  std::vector<size_t> todo;
  std::vector<RunSpec> todo_specs;
  for (const size_t i : order) {
    const std::filesystem::path dir = std::filesystem::path(out.staging()) / specs[i].dir;
    if (const std::optional<RunMetrics> done = FinishedRun((dir / "metrics.json").string())) {
      a.runs[i].metrics = *done;
    } else {
      std::filesystem::remove_all(dir);  // what it left of the run: a time series, a temporary
      todo.push_back(i);
      todo_specs.push_back(std::move(specs[i]));
    }
  }
  const int resumed = static_cast<int>(specs.size() - todo.size());
  const std::string label =
      "ablation" + (resumed ? " (" + std::to_string(resumed) + " already done)" : "");
  const auto start = std::chrono::steady_clock::now();
  WatchRun watch;
  if (o.watch) {
    watch = [&](size_t k, const RunSpec& spec, const Scene& scene) -> std::unique_ptr<RunWatcher> {
      if (!watched(todo[k])) return nullptr;
      const std::string dir = out.File(spec.dir);
      std::filesystem::create_directories(dir);
      return o.watch->Watch(spec, scene, dir);
    };
  }
  const std::vector<RunOutcome> outcomes =
      RunBatch(scenarios, todo_specs, a.jobs, out, StderrProgress(label, resumed), watch);
  a.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (size_t k = 0; k < outcomes.size(); ++k) {
    a.runs[todo[k]].metrics = outcomes[k].metrics;
    a.runs[todo[k]].wall_seconds = outcomes[k].wall_seconds;
  }
  if (o.watch) o.watch->Finish(a, out.staging(), a.jobs);
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const std::string resolved = out.File("scenarios/" + a.scenarios[i] + ".resolved.yaml");
    WriteFileAtomic(resolved, ResolvedYaml(scenarios[i], resolved));
  }
  for (const std::string& label : a.controllers) {
    const Column& column = columns.at(label);
    if (column.id == label) continue;
    std::string text;
    for (const std::string& set : column.sets) text += set + "\n";
    WriteFileAtomic(out.File("variants/" + label + ".txt"), text);
  }
  WriteFileAtomic(out.File("summary.json"), SummaryJson(a).dump(1) + "\n");
  WriteFileAtomic(out.File("table.md"), TableMarkdown(a));
  WriteFileAtomic(out.File("table.csv"), TableCsv(a));
  WriteFileAtomic(out.File("table.tex"), TableLatex(a));
  // "best" named once the runs are in; left out when no controller is ranked everywhere
  std::vector<std::string> chosen;
  for (const std::string& id : baselines) {
    const std::optional<std::string> b = id == kBestBaseline ? BestController(a) : id;
    if (b && std::find(chosen.begin(), chosen.end(), *b) == chosen.end()) chosen.push_back(*b);
  }
  const std::vector<PairedDifference> paired = PairedDifferences(a, chosen);
  WriteFileAtomic(out.File("paired.md"), PairedMarkdown(a, paired));
  WriteFileAtomic(out.File("paired.csv"), PairedCsv(paired));
  out.Commit();
  return a;
}

nlohmann::json SummaryJson(const Ablation& a) {
  nlohmann::json runs = nlohmann::json::array();
  for (const AblationRun& r : a.runs) {
    runs.push_back({{"scenario", r.scenario},
                    {"controller", r.controller},
                    {"seed", r.seed},
                    {"metrics", ToJson(r.metrics)}});
  }
  nlohmann::json provenance = SoftwareJson();
  provenance["scenario_hashes"] = a.scenario_hashes;
  return {{"provenance", provenance},
          {"scenarios", a.scenarios},
          {"controllers", a.controllers},
          {"runs", runs}};
}

Ablation ReadSummary(const std::string& path) {
  std::string why;
  const std::optional<std::string> text = ReadFileText(path, &why);
  if (!text) {
    throw InputError({path, 0, 0}, "", "cannot open (is this an ablation's output?): " + why);
  }
  return SummaryFromText(*text, path);
}

Ablation SummaryFromText(const std::string& text, const std::string& path) {
  try {
    const nlohmann::json j = ParseJson(text, path);
    Ablation a;
    a.scenarios = j.at("scenarios").get<std::vector<std::string>>();
    a.controllers = j.at("controllers").get<std::vector<std::string>>();
    const nlohmann::json& p = j.at("provenance");
    a.scenario_hashes = p.at("scenario_hashes").get<std::vector<std::string>>();
    a.provenance = ProvenanceLine("mmbench " + p.at("mmbench").get<std::string>() + " (git " +
                                      p.at("git").get<std::string>() + "), MuJoCo " +
                                      p.at("mujoco").get<std::string>(),
                                  a.scenarios, a.scenario_hashes);
    for (const auto& r : j.at("runs")) {
      a.runs.push_back({r.at("scenario"), r.at("controller"), r.at("seed"),
                        MetricsFromJson(r.at("metrics")), 0.0});
    }
    return a;
  } catch (const nlohmann::json::exception& e) {
    throw InputError({path, 0, 0}, "", std::string("not an mmbench summary: ") + e.what());
  }
}

}  // namespace mmbench
