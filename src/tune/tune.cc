#include "tune/tune.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <sstream>
#include <thread>

#include "batch/ablation.h"
#include "batch/batch.h"
#include "batch/table.h"
#include "config/hash.h"
#include "config/problems.h"
#include "config/yaml_writer.h"
#include "controllers/registry.h"
#include "record/output_dir.h"
#include "record/write_file.h"
#include "scenario/load.h"
#include "scenario/provenance.h"
#include "tune/search_space.h"

namespace mmbench {
namespace {

// the share of the evaluations the global search spends; the local search has the rest
constexpr double kGlobalShare = 0.6;
// the local search's first step, in the unit cube
constexpr double kLocalStep = 0.1;

// the fewest evaluations each phase needs: a global population of n + 1 and a step, and the
// 2n + 1 points of the local search's first quadratic model and a step
int GlobalMinimum(int n) { return n + 2; }
int LocalMinimum(int n) { return 2 * n + 2; }

struct TraceRow {
  std::string phase;
  std::vector<std::string> values;  // one per dimension
  Score score;
  int runs = 0;  // spent on it: 0 when it met a point evaluated before
};

std::string TraceHeader(const SearchSpace& space) {
  std::string line = "evaluation,phase";
  for (const Dimension& d : space.dimensions) line += "," + CsvField(d.name);
  return line + ",objective,ok,degraded,lost,runs";
}

std::string TraceCsv(const SearchSpace& space, const std::vector<TraceRow>& rows) {
  std::string text = TraceHeader(space) + "\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    const TraceRow& r = rows[i];
    text += std::to_string(i + 1) + "," + r.phase;
    for (const std::string& v : r.values) text += "," + v;
    text += "," + FormatDouble(r.score.objective) + "," + std::to_string(r.score.ok) + "," +
            std::to_string(r.score.degraded) + "," + std::to_string(r.score.lost) + "," +
            std::to_string(r.runs) + "\n";
  }
  return text;
}

// the rows of an interrupted tuning's trace (the same identity: the same space), none if absent
std::vector<TraceRow> ReadTrace(const std::string& path, const SearchSpace& space) {
  std::ifstream in(path);
  std::string line;
  std::vector<TraceRow> rows;
  if (!std::getline(in, line) || line != TraceHeader(space)) return rows;
  const size_t n = space.dimensions.size();
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = CsvCells(line);
    if (cells.size() != n + 7) break;
    TraceRow r;
    r.phase = cells[1];
    r.values.assign(cells.begin() + 2, cells.begin() + 2 + n);
    try {
      r.score.objective = std::stod(cells[n + 2]);
      r.score.ok = std::stoi(cells[n + 3]);
      r.score.degraded = std::stoi(cells[n + 4]);
      r.score.lost = std::stoi(cells[n + 5]);
      r.runs = std::stoi(cells[n + 6]);
    } catch (const std::logic_error&) {
      break;  // not what a tuning wrote: the evaluations from here are run again
    }
    rows.push_back(r);
  }
  return rows;
}

// `x` to four significant digits, for people
std::string Short(double x) {
  std::ostringstream s;
  s << std::setprecision(4) << x;
  return s.str();
}

std::string Duration(double seconds) {
  const long s = std::lround(seconds);
  if (s < 60) return std::to_string(s) + " s";
  if (s < 3600) return std::to_string(s / 60) + " min " + std::to_string(s % 60) + " s";
  return std::to_string(s / 3600) + " h " + std::to_string(s % 3600 / 60) + " min";
}

// The training runs, the trace and the best point: what the searches' objective calls.
class Evaluator {
 public:
  Evaluator(const TuneOptions& o, const SearchSpace& space, std::vector<const ScenarioFile*> files,
            std::vector<std::string> base_sets, int evaluations, int jobs, OutputDir& out)
      : o_(o),
        space_(space),
        files_(std::move(files)),
        base_sets_(std::move(base_sets)),
        evaluations_(evaluations),
        jobs_(jobs),
        out_(out),
        replay_(ReadTrace(out.File("trace.csv"), space)) {}

  // the objective at `u`, the phase named for the trace
  double Evaluate(const std::vector<double>& u, const std::string& phase) {
    TraceRow row{phase, space_.ValueTexts(u), {}, 0};
    const size_t k = rows_.size();
    if (k < replay_.size() && replay_[k].values == row.values && replay_[k].phase == phase) {
      row = replay_[k];  // evaluated before the kill
      ++resumed_;
    } else {
      replay_.clear();  // past what the interrupted one reached
      const auto seen = std::find_if(rows_.begin(), rows_.end(),
                                     [&](const TraceRow& r) { return r.values == row.values; });
      if (seen != rows_.end()) {
        row.score = seen->score;
      } else {
        row.score = Run(u);
        row.runs = row.score.runs();
      }
    }
    rows_.push_back(row);
    runs_ += row.runs;
    if (rows_.size() == 1 || row.score.objective < rows_[best_].score.objective) {
      best_ = rows_.size() - 1;
      best_u_ = u;
    }
    WriteFileAtomic(out_.File("trace.csv"), TraceCsv(space_, rows_));
    Report(row);
    return row.score.objective;
  }

  const std::vector<TraceRow>& rows() const { return rows_; }
  const std::vector<double>& best_u() const { return best_u_; }
  const TraceRow& best() const { return rows_[best_]; }
  int runs() const { return runs_; }

 private:
  Score Run(const std::vector<double>& u) {
    std::vector<std::string> sets = base_sets_;
    const std::vector<std::string> point = space_.Overrides(u);
    sets.insert(sets.end(), point.begin(), point.end());
    const size_t per = static_cast<size_t>(o_.train_seeds);
    BatchPlan plan;
    plan.runs = files_.size() * per;
    plan.scenes = files_.size();
    plan.scene_of = [&](size_t i) { return static_cast<int>(i / per); };
    plan.scene = [&](int s) { return files_[s]->Load(sets); };
    plan.spec = [&](size_t i, const Scenario& scene) {
      RunSpec spec;
      spec.scene = static_cast<int>(i / per);
      spec.scenario = scene;
      spec.scenario.seed = kTrainingSeedBase + 1 + i % per;
      return spec;
    };
    std::vector<RunMetrics> metrics(plan.runs);
    const auto start = std::chrono::steady_clock::now();
    RunBatch(
        plan, jobs_,
        [&](size_t i, const RunSpec&, const RunOutcome& outcome, const Timeseries&) {
          metrics[i] = outcome.metrics;
          if (outcome.failure) metrics[i].status.state = "failed";
        },
        nullptr);
    run_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    runs_timed_ += static_cast<int>(plan.runs);
    return ScoreRuns(metrics, o_.objective);
  }

  void Report(const TraceRow& row) {
    const TraceRow& b = best();
    std::ostringstream line;
    line << "tune " << space_.controller << ": evaluation " << rows_.size() << " of "
         << evaluations_ << " (" << row.phase << "): " << Short(row.score.objective) << " N; best "
         << Short(b.score.objective) << " N (evaluation " << best_ + 1 << "); " << runs_ << " runs";
    if (resumed_) line << " (" << resumed_ << " evaluations resumed)";
    if (runs_timed_ > 0) {
      const int left = std::max(0, o_.budget - runs_);
      line << "; ETA " << Duration(run_seconds_ / runs_timed_ * left) << " at most";
    }
    std::cerr << line.str() << '\n';
  }

  const TuneOptions& o_;
  const SearchSpace& space_;
  std::vector<const ScenarioFile*> files_;
  std::vector<std::string> base_sets_;
  int evaluations_, jobs_;
  OutputDir& out_;
  std::vector<TraceRow> replay_, rows_;
  size_t best_ = 0;
  std::vector<double> best_u_;
  int runs_ = 0, resumed_ = 0, runs_timed_ = 0;
  double run_seconds_ = 0.0;
};

// One NLopt search of `evaluations` evaluations from `u`, its objective the evaluator's; an
// exception of the objective (an interruption, a failed batch) is rethrown, not swallowed.
void Search(nlopt::algorithm algorithm, const std::string& phase, int evaluations, int population,
            std::vector<double> u, Evaluator& evaluator) {
  if (evaluations <= 0) return;
  const unsigned n = static_cast<unsigned>(u.size());
  nlopt::opt opt(algorithm, n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(evaluations);
  if (population > 0) opt.set_population(static_cast<unsigned>(population));
  if (phase == "local") {
    opt.set_initial_step(kLocalStep);
    opt.set_xtol_abs(1e-4);
  }
  // NLopt may ask past its maxeval; the phase ends there, within the budget
  struct Call {
    Evaluator* evaluator;
    const std::string* phase;
    int left;
    std::exception_ptr failure;
  } call{&evaluator, &phase, evaluations, nullptr};
  opt.set_min_objective(
      [](unsigned m, const double* x, double*, void* data) {
        Call& c = *static_cast<Call*>(data);
        if (c.left-- <= 0) throw nlopt::forced_stop();
        try {
          return c.evaluator->Evaluate(std::vector<double>(x, x + m), *c.phase);
        } catch (...) {
          c.failure = std::current_exception();
          throw nlopt::forced_stop();
        }
      },
      &call);
  double value = 0.0;
  try {
    opt.optimize(u, value);
  } catch (const nlopt::forced_stop&) {
  } catch (const nlopt::roundoff_limited&) {  // ends the phase; its best is kept
  }
  if (call.failure) std::rethrow_exception(call.failure);
}

}  // namespace

TuneResult RunTune(const TuneOptions& o) {
  const Location command{"command line", 0, 0};
  const std::string unknown = Check::OneOf(ControllerIds()).Violation(o.controller);
  if (!unknown.empty()) throw InputError(command, "", unknown);
  if (o.budget < 1 || o.budget > kMaxTuneBudget) {
    throw InputError({"command line (--budget)", 0, 0}, "",
                     "must be 1 to " + std::to_string(kMaxTuneBudget) + " runs");
  }
  if (o.train_seeds < 1 || o.train_seeds > 1000) {
    throw InputError({"command line (--train-seeds)", 0, 0}, "", "must be 1 to 1000");
  }
  if (!std::isfinite(o.objective.penalty) || o.objective.penalty < 0.0) {
    throw InputError({"command line (--penalty)", 0, 0}, "", "must be a number >= 0 (N)");
  }

  // the training scenarios, each with the controller and the overrides, checked before anything
  const std::vector<std::string> files =
      o.scenario_files.empty() ? PaperScenarios() : o.scenario_files;
  std::vector<std::string> base_sets = o.sets;
  base_sets.push_back("control.controller=" + o.controller);
  std::vector<std::unique_ptr<ScenarioFile>> parsed;
  std::vector<const ScenarioFile*> scenario_files;
  std::vector<Scenario> scenarios;
  for (const std::string& f : files) {
    parsed.push_back(std::make_unique<ScenarioFile>(f));
    scenario_files.push_back(parsed.back().get());
    scenarios.push_back(parsed.back()->Load(base_sets));
  }
  const SearchSpace space =
      MakeSearchSpace(o.controller, files[0], scenarios[0], base_sets, o.ranges);
  const int n = static_cast<int>(space.dimensions.size());
  const int per_evaluation = static_cast<int>(files.size()) * o.train_seeds;
  if (o.budget / per_evaluation > kMaxTuneBudget) throw InputError(command, "", "too many runs");
  const int evaluations = o.budget / per_evaluation;
  const auto global_of = [](int e) { return static_cast<int>(std::lround(kGlobalShare * e)); };
  const auto fits = [&](int e) {
    return global_of(e) >= GlobalMinimum(n) && e - global_of(e) >= LocalMinimum(n);
  };
  if (!fits(evaluations)) {
    int needed = evaluations + 1;
    while (!fits(needed)) ++needed;
    throw InputError({"command line (--budget)", 0, 0}, "",
                     std::to_string(o.budget) + " runs are " + std::to_string(evaluations) +
                         " evaluations of " + std::to_string(per_evaluation) +
                         " training runs; the " + std::to_string(n) + " dimensions of " +
                         o.controller + " need at least " + std::to_string(needed) + " (" +
                         std::to_string(needed * per_evaluation) + " runs)");
  }
  const int global = global_of(evaluations);
  const int local = evaluations - global;
  const int population = std::clamp((global - 1) / 2, n + 1, 10 * (n + 1));

  // what an interrupted tuning must have been to be resumed
  std::string identity =
      SoftwareLine() + "\ncontroller=" + o.controller + "\nbudget=" + std::to_string(o.budget) +
      "\nseed=" + std::to_string(o.seed) + "\ntrain_seeds=" + std::to_string(o.train_seeds) +
      "\npenalty=" + FormatDouble(o.objective.penalty) + "\n";
  for (const Dimension& d : space.dimensions) {
    identity += d.name + " " + FormatDouble(d.tunable.lo) + " " + FormatDouble(d.tunable.hi) +
                (d.tunable.log ? " log\n" : " linear\n");
  }
  for (const Scenario& s : scenarios) identity += ResolvedYaml(s);
  OutputDir out(o.out, {"tune", o.force, "tune " + Hex(Fnv1a64(identity))});

  const int jobs =
      o.jobs > 0 ? o.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  TuneResult r;
  Evaluator evaluator(o, space, scenario_files, base_sets, evaluations, jobs, out);
  const auto start = std::chrono::steady_clock::now();
  // the published values first, then the global search (from a population that holds them, met
  // again at no cost) and the local one from the best point
  evaluator.Evaluate(space.Published(), "published");
  nlopt::srand(o.seed);
  Search(nlopt::GN_CRS2_LM, "global", global - 1, population, space.Published(), evaluator);
  Search(n >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_COBYLA, "local", local, 0, evaluator.best_u(),
         evaluator);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  r.evaluations = static_cast<int>(evaluator.rows().size());
  r.runs = evaluator.runs();
  r.published = evaluator.rows().front().score.objective;
  r.best = evaluator.best().score.objective;
  r.values = evaluator.best().values;

  std::string names;
  for (const Scenario& s : scenarios) names += (names.empty() ? "" : ", ") + s.name;
  const std::string seeds =
      std::to_string(kTrainingSeedBase + 1) +
      (o.train_seeds > 1 ? "-" + std::to_string(kTrainingSeedBase + o.train_seeds) : "");
  const std::string header =
      o.controller + " tuned by mmbench tune (docs/tuning.md): objective " + Short(r.best) +
      " N against " + Short(r.published) + " N at the published values,\nover " +
      std::to_string(per_evaluation) + " runs of " + names + " at training seeds " + seeds + "; " +
      std::to_string(r.evaluations) + " evaluations, " + std::to_string(r.runs) +
      " runs of a budget of " + std::to_string(o.budget) + ", seed " + std::to_string(o.seed) +
      "\n" + SoftwareLine();
  WriteFileAtomic(out.File("tuned.yaml"),
                  TunedFragment(space, evaluator.best_u(), scenarios[0], header));

  nlohmann::json dims = nlohmann::json::array();
  for (size_t i = 0; i < space.dimensions.size(); ++i) {
    const Dimension& d = space.dimensions[i];
    dims.push_back({{"name", d.name},
                    {"help", d.tunable.help},
                    {"lo", d.tunable.lo},
                    {"hi", d.tunable.hi},
                    {"scale", d.tunable.log ? "log" : "linear"},
                    {"published", FormatDouble(d.published)},
                    {"tuned", r.values[i]}});
  }
  nlohmann::json training = nlohmann::json::array();
  for (const Scenario& s : scenarios) {
    training.push_back({{"scenario", s.name}, {"hash", ScenarioHash(s)}});
  }
  const nlohmann::json provenance = {
      {"software", SoftwareLine()},
      {"controller", o.controller},
      {"dimensions", dims},
      {"training",
       {{"scenarios", training},
        {"seeds", {kTrainingSeedBase + 1, kTrainingSeedBase + o.train_seeds}}}},
      {"objective",
       {{"definition", "mean force RMSE (capped), + penalty per run not ok"},
        {"cap", kForceRmseCap},
        {"penalty", o.objective.penalty},
        {"published", r.published},
        {"tuned", r.best}}},
      {"search",
       {{"budget", o.budget},
        {"evaluations", evaluations},
        {"runs_per_evaluation", per_evaluation},
        {"seed", o.seed},
        {"global",
         {{"method", "NLopt GN_CRS2_LM"}, {"evaluations", global}, {"population", population}}},
        {"local",
         {{"method", n >= 2 ? "NLopt LN_BOBYQA" : "NLopt LN_COBYLA"},
          {"evaluations", local},
          {"initial_step", kLocalStep}}},
        {"evaluations_made", r.evaluations},
        {"runs_spent", r.runs}}}};
  WriteFileAtomic(out.File("tune.json"), provenance.dump(1) + "\n");
  out.Commit();
  return r;
}

}  // namespace mmbench
