#include "report/parts.h"

#include <iomanip>
#include <optional>
#include <sstream>

#include "batch/table.h"
#include "report/folder.h"
#include "report/html.h"
#include "report/markdown.h"

namespace mmbench::report {

using nlohmann::json;

std::string Number(const json& value) {
  if (value.is_null()) return "n/a";
  if (value.is_number_float()) {
    std::ostringstream out;
    out << std::setprecision(6) << value.get<double>();
    return out.str();
  }
  return value.is_string() ? value.get<std::string>() : value.dump();
}

std::string KeyValueTable(const Rows& rows) {
  std::string html = "<div class=\"table\"><table class=\"kv\"><tbody>\n";
  for (const auto& [key, value] : rows) {
    html += "<tr><th>" + EscapeHtml(key) + "</th><td>" + EscapeHtml(value) + "</td></tr>\n";
  }
  return html + "</tbody></table></div>\n";
}

std::string CsvToHtml(const std::string& text) {
  std::string html, notes;
  std::istringstream in(text);
  bool header = true;
  html += "<div class=\"table\"><table>\n";
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      notes += "<p>" + EscapeHtml(line.substr(1)) + "</p>\n";
      continue;
    }
    const std::vector<std::string> cells = CsvCells(line);
    const char* tag = header ? "th" : "td";
    html += "<tr>";
    for (const std::string& cell : cells) {
      html += std::string("<") + tag + ">" + EscapeHtml(cell) + "</" + tag + ">";
    }
    html += "</tr>\n";
    header = false;
  }
  return html + "</table></div>\n" + notes;
}

std::string TablesHtml(const fs::path& root, const fs::path& dir,
                       const std::vector<std::string>& names) {
  std::string html;
  for (const std::string& name : names) {
    const fs::path md = dir / (name + ".md"), csv = dir / (name + ".csv");
    if (!IsFile(md) && !IsFile(csv)) continue;
    if (!IsFile(md)) {
      html += "<h3>" + EscapeHtml(csv.filename().string()) + "</h3>\n" +
              CsvToHtml(ReadBytes(root, csv));
      continue;
    }
    const std::string text = ReadBytes(root, md);
    // named by the file unless its first line is a heading of its own
    if (text.rfind("# ", 0) != 0) html += "<h3>" + EscapeHtml(md.filename().string()) + "</h3>\n";
    html += MarkdownToHtml(text, 2);
  }
  return html;
}

std::string TableFolderHtml(const fs::path& root, const fs::path& folder) {
  std::vector<std::string> names;
  for (const fs::path& p : FilesIn(folder, {".md", ".csv"})) {
    const std::string stem = p.stem().string();
    if (names.empty() || names.back() != stem) names.push_back(stem);
  }
  return TablesHtml(root, folder, names);
}

std::string FigureId(const std::string& name) { return "figure-" + name; }

std::string FiguresHtml(const std::vector<Figure>& figures, const fs::path& dir) {
  std::string html;
  int number = 0;
  for (const Figure& figure : figures) {
    const fs::path& png = figure.png;
    const std::string name = EscapeHtml(Relative(png, dir));
    std::string why;
    const std::optional<std::string> bytes = ReadEmbeddable(dir, png, &why);
    const std::string caption =
        figure.caption.empty() ? name : EscapeHtml(figure.caption) + " (" + name + ")";
    html += "<figure id=\"" + EscapeHtml(FigureId(Relative(png, dir))) + "\">" +
            (bytes ? "<img alt=\"" + name + "\" src=\"" + DataUri("image/png", *bytes) + "\">"
                   : "<p class=\"empty\">not embedded: " + EscapeHtml(why) + "</p>") +
            "<figcaption>Figure " + std::to_string(++number) + ". " + caption +
            "</figcaption></figure>\n";
  }
  return html;
}

std::string VideosHtml(const std::vector<fs::path>& videos, const fs::path& dir) {
  std::string html;
  for (const fs::path& video : videos) {
    const std::string mime = Extension(video) == ".webm" ? "video/webm" : "video/mp4";
    const std::string name = Relative(video, dir);
    std::string why;
    const std::optional<std::string> bytes = ReadEmbeddable(dir, video, &why);
    html += "<figure>" +
            (bytes ? "<video controls muted src=\"" + DataUri(mime, *bytes) + "\"></video>"
                   : "<p class=\"empty\">not embedded: " + EscapeHtml(why) + "</p>") +
            "<figcaption>" + EscapeHtml(name) + "</figcaption></figure>\n";
  }
  return html;
}

std::vector<Claim> ParseClaims(const std::string& text) {
  std::vector<Claim> claims;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    bool verdict_line = false;
    for (const Verdict v : {Verdict::kPass, Verdict::kFail, Verdict::kNotEvaluable}) {
      const std::string word = VerdictText(v) + " ";
      if (line.rfind(word, 0) != 0) continue;
      Claim c;
      c.verdict = v;
      c.text = line.substr(word.size());
      if (c.text.rfind('(', 0) == 0 && c.text.find(") ") != std::string::npos) {
        c.id = c.text.substr(0, c.text.find(") ") + 1);
        c.text = c.text.substr(c.id.size() + 1);
      }
      claims.push_back(c);
      verdict_line = true;
      break;
    }
    if (verdict_line) continue;
    const size_t start = line.find_first_not_of(" \t");
    if (!claims.empty() && start > 0 && start != std::string::npos) {
      std::string& evidence = claims.back().evidence;
      evidence += (evidence.empty() ? "" : " ") + line.substr(start);
    }
  }
  return claims;
}

std::string ClaimsHtml(const std::vector<Claim>& claims, const std::string& source) {
  int pass = 0, fail = 0, unevaluable = 0;
  std::string rows;
  for (const Claim& c : claims) {
    const char* css = c.verdict == Verdict::kPass   ? "pass"
                      : c.verdict == Verdict::kFail ? "fail"
                                                    : "unevaluable";
    (c.verdict == Verdict::kPass ? pass : c.verdict == Verdict::kFail ? fail : unevaluable)++;
    std::string text = c.text;
    if (!c.missing.empty()) text += " (missing: " + c.missing + ")";
    rows += std::string("<tr><td class=\"verdict ") + css + "\">" +
            EscapeHtml(VerdictText(c.verdict)) + "</td><td>" + EscapeHtml(c.id) + "</td><td>" +
            EscapeHtml(text) + "</td><td class=\"evidence\">" + EscapeHtml(c.evidence) +
            "</td></tr>\n";
  }
  std::ostringstream html;
  html << "<p>" << pass << " pass, " << fail << " fail, " << unevaluable << " not evaluable; "
       << EscapeHtml(source) << ".</p>\n"
       << "<div class=\"table\"><table class=\"claims\">\n<thead><tr><th>verdict</th><th>claim"
          "</th><th>what it says</th><th>evidence</th></tr></thead>\n<tbody>\n"
       << rows << "</tbody></table></div>\n";
  return html.str();
}

Rows ResolvedScenarios(const fs::path& folder, const fs::path& dir) {
  Rows rows;
  for (const fs::path& yaml : FilesIn(folder, {".yaml"})) {
    std::istringstream in(ReadBytes(dir, yaml));
    std::string line;
    for (int i = 0; i < 2 && std::getline(in, line); ++i) {
    }
    if (line.rfind("# ", 0) == 0) rows.push_back({Relative(yaml, dir), line.substr(2)});
  }
  return rows;
}

Rows ProvenanceRows(const json& provenance) {
  Rows rows;
  for (const auto& [key, value] : provenance.items()) {
    std::string text;
    if (value.is_array()) {
      for (const json& v : value) text += (text.empty() ? "" : ", ") + Number(v);
    } else {
      text = Number(value);
    }
    rows.push_back({key, text});
  }
  return rows;
}

std::string Join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

}  // namespace mmbench::report
