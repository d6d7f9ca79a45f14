#include "report/report.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

#include "batch/ablation.h"
#include "batch/claims.h"
#include "batch/run_folder.h"
#include "config/problems.h"
#include "record/write_file.h"
#include "report/folder.h"
#include "report/html.h"
#include "report/markdown.h"
#include "report/parts.h"
#include "scenario/provenance.h"

namespace mmbench {
namespace {

using namespace report;  // the parts of this page (folder.h, parts.h)
using nlohmann::json;

struct Section {
  std::string id, title, html;
};

// The provenance section: `rows`, the resolved scenarios, the folder's mark, and this page's maker.
Section ProvenanceSection(const fs::path& dir, Rows rows) {
  for (const fs::path& folder : {dir, dir / "scenarios"}) {
    for (auto& row : ResolvedScenarios(folder, dir)) rows.push_back(std::move(row));
  }
  if (IsFile(dir / ".mmbench-output")) {
    std::string mark = ReadBytes(dir, dir / ".mmbench-output");
    while (!mark.empty() && mark.back() == '\n') mark.pop_back();
    rows.push_back({".mmbench-output", mark});
  }
  rows.push_back({"this page", "mmbench report, " + SoftwareLine()});
  return {"provenance", "Provenance", KeyValueTable(rows)};
}

// The folders inside `dir` that are output folders of their own.
std::string NestedHtml(const fs::path& dir) {
  std::vector<std::string> items;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (!IsFolder(it->path())) continue;
    const std::string name = it->path().filename().string();
    if (name == "runs" || name == "scenarios" || name == "figures" || name == "plots" ||
        name == "tables" || name == "frames" || name[0] == '.') {
      continue;
    }
    try {
      items.push_back(name + " (" + FolderKindName(DetectFolderKind(it->path().string())) + ")");
    } catch (const InputError&) {
    }
  }
  if (items.empty()) return "";
  std::sort(items.begin(), items.end());
  std::string html =
      "<p>Output folders inside this one, each with a report of its own (<code>mmbench report "
      "DIR/NAME</code>):</p>\n<ul>\n";
  for (const std::string& item : items) html += "<li>" + EscapeHtml(item) + "</li>\n";
  return html + "</ul>\n";
}

std::string StatusCounts(const std::vector<std::string>& states) {
  std::vector<std::pair<std::string, int>> counts;
  for (const std::string& s : states) {
    auto it =
        std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == s; });
    if (it == counts.end()) {
      counts.push_back({s, 1});
    } else {
      ++it->second;
    }
  }
  std::string text = std::to_string(states.size()) + " runs";
  for (const auto& [state, n] : counts) text += ", " + std::to_string(n) + " " + state;
  return text;
}

void AblationSections(const fs::path& dir, std::vector<Section>& sections) {
  const Ablation a =
      SummaryFromText(ReadBytes(dir, dir / "summary.json"), (dir / "summary.json").string());
  std::vector<std::string> states;
  for (const AblationRun& r : a.runs) states.push_back(r.metrics.status.state);
  sections.push_back({"summary", "Ablation",
                      KeyValueTable({{"scenarios", Join(a.scenarios)},
                                     {"controllers", Join(a.controllers)},
                                     {"runs", StatusCounts(states)}})});

  if (IsFile(dir / "claims.txt")) {
    sections.push_back({"claims", "The paper's claims",
                        ClaimsHtml(ParseClaims(ReadBytes(dir, dir / "claims.txt")),
                                   "from claims.txt (mmbench check-claims)")});
  } else if (std::count(a.scenarios.begin(), a.scenarios.end(), "low_dynamic") &&
             std::count(a.scenarios.begin(), a.scenarios.end(), "high_dynamic")) {
    sections.push_back(
        {"claims", "The paper's claims",
         ClaimsHtml(CheckClaims(a), "checked on summary.json, as check-claims does")});
  }
  sections.push_back({"tables", "Tables", TablesHtml(dir, dir, {"table", "paired"})});
  sections.push_back(
      {"figures", "Figures",
       FiguresHtml(AblationFigures(FilesIn(dir / "figures", {".png"}), a.scenarios), dir)});

  const json summary = ReadJson(dir, dir / "summary.json");
  Rows rows;
  if (summary.contains("provenance")) {
    json provenance = summary["provenance"];
    provenance.erase("scenario_hashes");  // below, with their scenarios' names
    rows = ProvenanceRows(provenance);
  }
  std::vector<std::string> hashes;
  for (size_t i = 0; i < a.scenarios.size() && i < a.scenario_hashes.size(); ++i) {
    hashes.push_back(a.scenarios[i] + " " + a.scenario_hashes[i]);
  }
  rows.push_back({"scenario hashes", Join(hashes)});
  sections.push_back(ProvenanceSection(dir, rows));
}

void SweepSections(const fs::path& dir, std::vector<Section>& sections) {
  const json file = ReadJson(dir, dir / "sweep.json");
  Rows rows;
  const json& s = file.at("sweep");
  rows.push_back({"name", Number(s.at("name"))});
  rows.push_back({"base scenario", Number(s.at("scenario"))});
  rows.push_back({"controllers", Join(s.at("controllers").get<std::vector<std::string>>())});
  rows.push_back({"seeds", Number(s.at("seeds")) + " per grid point (sweep seed " +
                               Number(s.at("seed")) + ")"});
  for (const json& axis : s.at("axes")) {
    rows.push_back({"axis " + Number(axis.at("key")),
                    Join(axis.at("values").get<std::vector<std::string>>())});
  }
  if (!s.at("set").empty()) {
    rows.push_back({"set", Join(s.at("set").get<std::vector<std::string>>())});
  }
  if (IsFile(dir / "summary.json")) {
    const json summary = ReadJson(dir, dir / "summary.json");
    std::string runs;
    for (const char* key : {"total", "done", "degraded", "failed"}) {
      if (summary.contains(key)) {
        runs += (runs.empty() ? "" : ", ") + Number(summary[key]) + " " + key;
      }
    }
    rows.push_back({"runs", runs});
  }
  sections.push_back({"summary", "Sweep", KeyValueTable(rows)});
  sections.push_back({"tables", "Tables", TableFolderHtml(dir, dir / "tables")});
  sections.push_back(
      {"figures", "Plots", FiguresHtml(Uncaptioned(FilesIn(dir / "plots", {".png"})), dir)});

  Rows provenance;
  if (file.contains("provenance")) provenance = ProvenanceRows(file["provenance"]);
  if (file.contains("hash")) provenance.push_back({"sweep hash", Number(file["hash"])});
  sections.push_back(ProvenanceSection(dir, provenance));
}

// The leaves of a metrics.json, by dotted path.
void Flatten(const json& j, const std::string& path, Rows& rows) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items())
      Flatten(value, path.empty() ? key : path + "." + key, rows);
  } else if (j.is_array() && !j.empty() && j.front().is_object()) {
    for (size_t i = 0; i < j.size(); ++i) Flatten(j[i], path + "." + std::to_string(i), rows);
  } else if (j.is_array()) {
    std::string text;
    for (const json& v : j)
      text += (text.empty() ? "" : ", ") + (v.is_array() ? v.dump() : Number(v));
    rows.push_back({path, "[" + text + "]"});
  } else {
    rows.push_back({path, Number(j)});
  }
}

// Which run `dir` holds: scenario, controller and seed from its scenario.resolved.yaml (mmbench
// run, render), or from the folder names of an ablation's run (runs/<scenario>/<controller>/
// seed_<n>); none that cannot be told.
Rows WhichRun(const fs::path& dir) {
  const fs::path own = dir / "scenario.resolved.yaml";
  if (IsFile(own)) {
    try {
      const YAML::Node s = YAML::Load(ReadBytes(dir, own));
      return {{"scenario", s["name"].as<std::string>()},
              {"controller", s["control"]["controller"].as<std::string>()},
              {"seed", s["seed"].as<std::string>()}};
    } catch (const YAML::Exception&) {
      return {};
    }
  }
  const std::optional<AblationRunFolder> run = ParseAblationRunFolder(dir.string());
  if (!run) return {};
  return {{"scenario", run->scenario}, {"controller", run->controller}, {"seed", run->seed}};
}

void RunSections(const fs::path& dir, std::vector<Section>& sections) {
  json metrics = ReadJson(dir, dir / "metrics.json");
  if (!metrics.is_object() || !metrics.contains("status")) {
    throw InputError({(dir / "metrics.json").string(), 0, 0}, "", "not a run's metrics.json");
  }
  // the headline: which run, how it ended, its force errors
  Rows rows = WhichRun(dir);
  const json& status = metrics["status"];
  rows.push_back({"status", Number(status.value("state", json("unknown")))});
  if (status.contains("reason")) rows.push_back({"reason", Number(status["reason"])});
  if (status.contains("reasons")) {
    for (const json& why : status["reasons"]) rows.push_back({"degraded", Number(why)});
  }
  int frames = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir / "frames", ec), end; !ec && it != end; it.increment(ec)) {
    frames += Extension(it->path()) == ".png";
  }
  const json force = metrics.value("force", json::object());
  for (const auto& [key, label] : {std::pair{"rmse", "force RMSE"}, std::pair{"mae", "force MAE"},
                                   std::pair{"sse", "force SSE (signed)"}}) {
    const json value = force.value(key, json());
    rows.push_back(
        {label, value.is_null() ? "n/a (its window was not recorded)" : Number(value) + " N"});
  }
  if (frames > 0) rows.push_back({"frames", std::to_string(frames) + " in frames/ (not embedded)"});
  sections.push_back({"summary", "Run", KeyValueTable(rows)});
  sections.push_back({"figures", "Figures", FiguresHtml(RunFigures(FilesIn(dir, {".png"})), dir)});

  const json provenance = metrics.value("provenance", json::object());
  metrics.erase("provenance");
  metrics.erase("status");
  Rows values;
  Flatten(metrics, "", values);
  sections.push_back({"tables", "Metrics (metrics.json)", KeyValueTable(values)});
  sections.push_back(ProvenanceSection(dir, ProvenanceRows(provenance)));
}

void CouplingSections(const fs::path& dir, std::vector<Section>& sections) {
  const json coupling = ReadJson(dir, dir / "coupling.json");
  sections.push_back({"tables", "Coupling-model validation", TablesHtml(dir, dir, {"coupling"})});
  sections.push_back({"figures", "Figures", FiguresHtml(Uncaptioned(FilesIn(dir, {".png"})), dir)});
  sections.push_back(ProvenanceSection(
      dir, ProvenanceRows(coupling.is_object() ? coupling.value("provenance", json::object())
                                               : json::object())));
}

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 2em auto; max-width: 1100px; padding: 0 1em;
       color: #222; background: #fff; line-height: 1.4; }
h1 { border-bottom: 2px solid #446; padding-bottom: .2em; }
h2 { border-bottom: 1px solid #ccd; margin-top: 2em; }
nav a { margin-right: 1em; }
.table { overflow-x: auto; margin: .8em 0; }
table { border-collapse: collapse; font-size: 13px; }
th, td { border: 1px solid #bbc; padding: 3px 7px; text-align: left; vertical-align: top; }
thead th, table.kv th { background: #eef0f6; }
tbody tr:nth-child(even) td { background: #f8f8fb; }
td.verdict { font-weight: bold; white-space: nowrap; }
td.pass { color: #fff; background: #2e7d32 !important; }
td.fail { color: #fff; background: #c62828 !important; }
td.unevaluable { color: #222; background: #f9c74f !important; }
td.evidence { font-size: 12px; color: #444; }
figure { margin: 1em 0; }
figure img, figure video, img.inline { max-width: 100%; border: 1px solid #ddd; }
img.inline { display: block; margin: .5em 0; }
figcaption { font-size: 13px; color: #555; }
code, pre { font-family: monospace; background: #f3f3f6; }
pre { padding: .5em; overflow-x: auto; }
.empty { color: #777; font-style: italic; }
)";

// An image of the README: a link to the figure of the page when it is one, else the PNG of the
// folder embedded; "" (its alt text) for anything else.
std::string ReadmeImage(const fs::path& dir, const std::vector<Section>& sections,
                        const std::string& alt, const std::string& target) {
  const fs::path file = (dir / target).lexically_normal();
  const std::string name = Relative(file, dir);
  if (fs::path(target).is_absolute() || name.empty() || name.rfind("..", 0) == 0 ||
      Extension(file) != ".png" || !IsFile(file)) {
    return "";
  }
  std::string why;
  const std::optional<std::string> bytes = ReadEmbeddable(dir, file, &why);
  if (!bytes) return "";
  const std::string id = EscapeHtml(FigureId(name));
  for (const Section& s : sections) {
    if (s.html.find("<figure id=\"" + id + "\">") != std::string::npos) {
      return "<a href=\"#" + id + "\">" + EscapeHtml(alt) + " (" + EscapeHtml(name) + ")</a>";
    }
  }
  return "<img class=\"inline\" alt=\"" + EscapeHtml(alt) + "\" src=\"" +
         DataUri("image/png", *bytes) + "\">";
}

// The file that tells a folder's kind.
const char* KindFile(FolderKind kind) {
  switch (kind) {
    case FolderKind::kAblation:
      return "summary.json";
    case FolderKind::kSweep:
      return "sweep.json";
    case FolderKind::kRun:
      return "metrics.json";
    case FolderKind::kCoupling:
      return "coupling.json";
  }
  return "";
}

}  // namespace

std::string FolderKindName(FolderKind kind) {
  switch (kind) {
    case FolderKind::kAblation:
      return "ablation";
    case FolderKind::kSweep:
      return "sweep";
    case FolderKind::kRun:
      return "run";
    case FolderKind::kCoupling:
      return "coupling";
  }
  return "";
}

FolderKind DetectFolderKind(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError({dir, 0, 0}, "", fs::exists(dir, ec) ? "not a folder" : "no such folder");
  }
  const fs::path d(dir);
  for (const FolderKind kind :
       {FolderKind::kSweep, FolderKind::kAblation, FolderKind::kCoupling, FolderKind::kRun}) {
    if (IsFile(d / KindFile(kind))) return kind;  // a sweep holds a summary.json too
  }
  throw InputError({dir, 0, 0}, "",
                   "not an mmbench output folder: it holds no sweep.json (a sweep), summary.json "
                   "(an ablation), coupling.json (mmbench coupling) or metrics.json (a run)");
}

std::string BuildReport(const std::string& dir) {
  const FolderKind kind = DetectFolderKind(dir);
  // the folder's own path resolved; nothing below it is reached through a link (folder.h)
  const fs::path d = fs::canonical(dir);
  std::vector<Section> sections;
  try {
    switch (kind) {
      case FolderKind::kAblation:
        AblationSections(d, sections);
        break;
      case FolderKind::kSweep:
        SweepSections(d, sections);
        break;
      case FolderKind::kRun:
        RunSections(d, sections);
        break;
      case FolderKind::kCoupling:
        CouplingSections(d, sections);
        break;
    }
  } catch (const json::exception& e) {  // a value of another type than mmbench writes
    throw InputError({(d / KindFile(kind)).string(), 0, 0}, "",
                     std::string("not what mmbench writes: ") + e.what());
  }
  const std::vector<fs::path> videos = Videos(d);
  if (!videos.empty()) {
    sections.insert(sections.end() - 1, {"videos", "Videos", VideosHtml(videos, d)});
  }
  if (IsFile(d / "README.md")) {
    const std::string readme = MarkdownToHtml(
        ReadBytes(d, d / "README.md"), 2, [&](const std::string& alt, const std::string& target) {
          return ReadmeImage(d, sections, alt, target);
        });
    sections.insert(sections.end() - 1, {"readme", "README.md", readme});
  }
  if (const std::string nested = NestedHtml(d); !nested.empty()) {
    sections.insert(sections.end() - 1, {"nested", "Folders inside", nested});
  }

  std::string name = d.filename().string();
  if (name.empty() || name == ".") name = d.parent_path().filename().string();
  const std::string title = FolderKindName(kind) + " " + name;
  std::string html =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta "
      "name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>mmbench "
      "report: " +
      EscapeHtml(title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>mmbench " +
      EscapeHtml(title) + "</h1>\n<nav>";
  for (const Section& s : sections) {
    html += "<a href=\"#" + s.id + "\">" + EscapeHtml(s.title) + "</a>";
  }
  html += "</nav>\n";
  for (const Section& s : sections) {
    html += "<section id=\"" + s.id + "\">\n<h2>" + EscapeHtml(s.title) + "</h2>\n" +
            (s.html.empty() ? "<p class=\"empty\">none in this folder</p>\n" : s.html) +
            "</section>\n";
  }
  return html + "</body>\n</html>\n";
}

void WriteReport(const std::string& dir, const std::string& out) {
  WriteFileAtomic(out, BuildReport(dir));
}

}  // namespace mmbench
