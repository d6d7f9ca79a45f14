// The HTML parts of a report: tables from a folder's markdown and CSV, name-value tables,
// embedded figures and videos, the claims with their verdicts, provenance rows.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "batch/claims.h"
#include "report/figure_order.h"

namespace mmbench::report {

namespace fs = std::filesystem;
using Rows = std::vector<std::pair<std::string, std::string>>;

// A JSON value as text: numbers to 6 digits, null as "n/a", strings unquoted.
std::string Number(const nlohmann::json& value);
// "a, b, c"
std::string Join(const std::vector<std::string>& items);
// A table of one name and value per row, both escaped.
std::string KeyValueTable(const Rows& rows);
// A CSV of mmbench (quoted fields, '#' provenance lines) as a table, its first row the header.
std::string CsvToHtml(const std::string& text);
// The tables of `dir` (below the report's folder `root`, folder.h) named `names`: each NAME.md,
// or NAME.csv when there is no markdown of it.
std::string TablesHtml(const fs::path& root, const fs::path& dir,
                       const std::vector<std::string>& names);
// Every table of a folder of tables (a sweep's tables/), a CSV only where no markdown has its name.
std::string TableFolderHtml(const fs::path& root, const fs::path& folder);
// The id of the figure of `name` (a path relative to the report's folder) in the page.
std::string FigureId(const std::string& name);
// The figures' PNGs, embedded, numbered, each captioned with its caption and its path relative
// to `dir` (the report's folder), and with FigureId of that path; one that is no PNG or too
// large is named, not embedded.
std::string FiguresHtml(const std::vector<Figure>& figures, const fs::path& dir);
// The videos (.mp4, .webm), embedded, each captioned with its path relative to `dir` (the
// report's folder); one that is not what its name says or too large is named, not embedded.
std::string VideosHtml(const std::vector<fs::path>& videos, const fs::path& dir);
// claims.txt as check-claims prints it: "VERDICT (id) text", then indented evidence lines.
std::vector<Claim> ParseClaims(const std::string& text);
// The claims' table, verdicts coloured, with a count of each verdict and where they come from.
std::string ClaimsHtml(const std::vector<Claim>& claims, const std::string& source);
// The header line of every resolved scenario (*.yaml) in `folder`, named relative to `dir`.
Rows ResolvedScenarios(const fs::path& folder, const fs::path& dir);
// The rows of a "provenance" object of mmbench's JSON; lists joined.
Rows ProvenanceRows(const nlohmann::json& provenance);

}  // namespace mmbench::report
