// mmbench report on small made-up folders: the tables' cells, the claims' verdicts, embedded
// figures and videos, escaped text, nothing loaded from outside, and a folder that is not an
// output refused (exit 2, nothing written).
#include "report/report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "batch/ablation.h"
#include "config/problems.h"
#include "report/html.h"
#include "report/markdown.h"
#include "support/cli.h"
#include "support/synthetic_ablation.h"

namespace mmbench {
namespace {

namespace fs = std::filesystem;
using testing::ReadFile;
using testing::RunMmbench;
using testing::TempDir;
using testing::WriteFile;

// The start of a PNG, with bytes that base64 pads and that need escaping if not encoded.
const std::string kPng = std::string("\x89PNG\r\n\x1a\n", 8) + "<&\"'>\x00\xff" + "x";

bool Has(const std::string& html, const std::string& part) {
  return html.find(part) != std::string::npos;
}

// Every src= and href= of the page is a data: URI or an anchor of the page.
void ExpectSelfContained(const std::string& html) {
  for (const std::string attribute : {"src=\"", "href=\""}) {
    for (size_t at = html.find(attribute); at != std::string::npos;
         at = html.find(attribute, at + 1)) {
      const std::string value = html.substr(at + attribute.size(), 8);
      EXPECT_TRUE(value.rfind("data:", 0) == 0 || value.rfind('#', 0) == 0) << value;
    }
  }
  EXPECT_FALSE(Has(html, "http://"));
  EXPECT_FALSE(Has(html, "https://"));
}

// An ablation folder: summary.json of the synthetic ablation, a table.md with markup in its text,
// claims.txt, a figure.
void WriteAblation(const fs::path& dir) {
  WriteFile(dir / "summary.json", SummaryJson(testing::Synthetic(1.77, false)).dump(1));
  WriteFile(dir / "table.md",
            "Force <script>alert(1)</script> & co.\n\n"
            "| Controller | low_dynamic RMSE |\n|---|---|\n"
            "| C1 | 0.899 (64.6%) |\n| <b>C9</b> | a & b |\n\n"
            "mmbench 0.1.0 (git abc), MuJoCo 2.2.2\n");
  WriteFile(dir / "claims.txt",
            "PASS (a) C1, C2 and C3 improve RMSE over C4\n     low_dynamic C1 rmse 0.899 < 2.538\n"
            "FAIL (b) C1 cuts |SSE| by 80 %\n     28 % FAILS\n"
            "NOT EVALUABLE (c) C1 is best (missing: C2 on high_dynamic)\n");
  WriteFile(dir / "figures/force_low_dynamic.png", kPng);
  WriteFile(dir / "other/extra.png", kPng + "2");
  WriteFile(dir / "README.md",
            "# Notes\n\n![force](figures/force_low_dynamic.png) ![more](other/extra.png) "
            "![far](../outside.png) ![web](https://example.org/a.png)\n");
  WriteFile(dir / "scenarios/low_dynamic.resolved.yaml",
            "# mmbench resolved scenario: every value this run used\n"
            "# mmbench 0.1.0 (git abc), MuJoCo 2.2.2; scenario hash 0123456789abcdef\nname: x\n");
}

TEST(Html, EscapesAndEncodes) {
  EXPECT_EQ(EscapeHtml("<a href=\"x\">'&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;");
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
  EXPECT_EQ(DataUri("image/png", "fo"), "data:image/png;base64,Zm8=");
}

TEST(Markdown, BlocksAndInline) {
  const std::string html = MarkdownToHtml(
      "# Title\n\ntext `a<b` **bold** [link](http://example.org)\nmore\n\n"
      "| k | v |\n|:--|--:|\n| `x|y` | 1 |\n\n- one\n  two\n- three\n\n    code <x>\n\n"
      "```yaml\nkey: [1]\n```\n",
      1);
  EXPECT_TRUE(Has(html, "<h2>Title</h2>"));
  EXPECT_TRUE(Has(MarkdownToHtml("![a &](x.png)"), "<p>a &amp;</p>"));
  EXPECT_TRUE(Has(html, "<p>text <code>a&lt;b</code> <strong>bold</strong> link more</p>"));
  EXPECT_TRUE(Has(html, "<th>k</th><th>v</th>"));
  EXPECT_TRUE(Has(html, "<td><code>x|y</code></td><td>1</td>"));
  EXPECT_TRUE(Has(html, "<ul>\n<li>one two</li>\n<li>three</li>\n</ul>"));
  EXPECT_TRUE(Has(html, "<pre><code>code &lt;x&gt;\n</code></pre>"));
  EXPECT_TRUE(Has(html, "<pre><code>key: [1]\n</code></pre>"));
  EXPECT_FALSE(Has(html, "example.org"));
}

TEST(Report, Ablation) {
  const TempDir temp("report_ablation");
  WriteAblation(temp.path());
  EXPECT_EQ(DetectFolderKind(temp.path().string()), FolderKind::kAblation);
  const std::string html = BuildReport(temp.path().string());

  // the table, its cells escaped
  EXPECT_TRUE(Has(html, "<th>Controller</th><th>low_dynamic RMSE</th>"));
  EXPECT_TRUE(Has(html, "<td>C1</td><td>0.899 (64.6%)</td>"));
  EXPECT_TRUE(Has(html, "<td>&lt;b&gt;C9&lt;/b&gt;</td><td>a &amp; b</td>"));
  EXPECT_TRUE(Has(html, "Force &lt;script&gt;alert(1)&lt;/script&gt; &amp; co."));
  EXPECT_FALSE(Has(html, "<script"));
  EXPECT_FALSE(Has(html, "<b>"));
  // the claims with their verdicts and evidence
  EXPECT_TRUE(Has(html,
                  "<td class=\"verdict pass\">PASS</td><td>(a)</td>"
                  "<td>C1, C2 and C3 improve RMSE over C4</td>"));
  EXPECT_TRUE(Has(html, "low_dynamic C1 rmse 0.899 &lt; 2.538"));
  EXPECT_TRUE(Has(html, "<td class=\"verdict fail\">FAIL</td><td>(b)</td>"));
  EXPECT_TRUE(Has(html, "<td class=\"verdict unevaluable\">NOT EVALUABLE</td><td>(c)</td>"));
  EXPECT_TRUE(Has(html, "1 pass, 1 fail, 1 not evaluable"));
  // the figure, embedded
  EXPECT_TRUE(Has(html, "src=\"" + DataUri("image/png", kPng) + "\""));
  EXPECT_TRUE(Has(html,
                  "<figcaption>Figure 1. Force tracking in low_dynamic: the measured "
                  "normal force on the wall of every controller (seed 1) against the desired "
                  "force, over the motion/force phase. (figures/force_low_dynamic.png)"
                  "</figcaption>"));
  // the README's images: a link to the figure above, one embedded, the others as their text
  EXPECT_TRUE(Has(html, "<figure id=\"figure-figures/force_low_dynamic.png\">"));
  EXPECT_TRUE(Has(html,
                  "<a href=\"#figure-figures/force_low_dynamic.png\">force "
                  "(figures/force_low_dynamic.png)</a>"));
  EXPECT_TRUE(Has(html, "<img class=\"inline\" alt=\"more\" src=\"" +
                            DataUri("image/png", kPng + "2") + "\">"));
  EXPECT_TRUE(Has(html, "> far web</p>"));
  // the provenance: the summary's, the resolved scenario's
  EXPECT_TRUE(Has(html, "scenario hashes"));
  EXPECT_TRUE(Has(html, "0123456789abcdef"));
  EXPECT_TRUE(Has(html, "scenarios/low_dynamic.resolved.yaml"));
  ExpectSelfContained(html);
}

// Every string that reaches a page from a stranger's names, read back by Python's HTML parser
// (tests/report/strict_html.py): folders, figures, a second PNG, a video, a sweep's tables and
// plots named with markup and quotes, a controller and a sweep axis named so, a README whose
// images' alt texts and targets carry them, markup in table cells and claims. Each string must
// come back as the text or attribute value it was, and no element, attribute or link may appear
// that mmbench does not write.
void ExpectParsedBack(const fs::path& page_dir, const std::string& html,
                      const std::vector<std::string>& expected) {
  WriteFile(page_dir / "page.html", html);
  std::string lines;
  for (const std::string& e : expected) lines += e + "\n";
  WriteFile(page_dir / "expected.txt", lines);
  const testing::Outcome parsed = testing::RunShell(
      "/usr/bin/python3 " + std::string(MMBENCH_SOURCE_DIR) + "/tests/report/strict_html.py '" +
      (page_dir / "page.html").string() + "' '" + (page_dir / "expected.txt").string() + "'");
  EXPECT_EQ(parsed.code, 0) << parsed.output;
  EXPECT_NE(parsed.output.find(std::to_string(expected.size()) + " strings checked"),
            std::string::npos)
      << parsed.output;
}

const std::string kEvil = "x\"' onerror=\"alert(1)\"<b>&amp;<i>'";  // no /: a file name
const std::string kFile = "f\"q\"<img>&'x";  // no /, no white space: a README image's target

TEST(Report, HostileNamesOfAnAblationComeBackAsTextThroughAnHtmlParser) {
  const TempDir temp("report_hostile");
  const fs::path dir = temp.path() / ("out " + kEvil);
  WriteAblation(dir);
  Ablation a = testing::Synthetic(1.77, false);
  a.controllers[1] += kEvil;
  for (AblationRun& r : a.runs) {
    if (r.controller == "C3") r.controller = a.controllers[1];
  }
  WriteFile(dir / "summary.json", SummaryJson(a).dump(1));
  WriteFile(dir / "figures" / (kFile + ".png"), kPng);
  WriteFile(dir / "other" / (kFile + "2.png"), kPng + "2");
  WriteFile(dir / (kFile + ".mp4"), "not really a video");
  WriteFile(dir / ("nested " + kEvil) / "metrics.json",
            R"({"status": {"state": "ok"}, "force": {"rmse": 1.5}})");
  WriteFile(dir / "README.md", "# R\n\n![alt " + kEvil + "](figures/" + kFile +
                                   ".png)\n\n![inline " + kEvil + "](other/" + kFile + "2.png)\n");
  ExpectParsedBack(temp.path(), BuildReport(dir.string()),
                   {"ablation out " + kEvil,                          // title and heading
                    "C3" + kEvil,                                     // a controller
                    "figures/" + kFile + ".png",                      // a caption and alt
                    "figure-figures/" + kFile + ".png",               // its id
                    "alt " + kEvil + " (figures/" + kFile + ".png)",  // the README's link
                    "inline " + kEvil,                                // an inline image's alt
                    kFile + ".mp4",                                   // a video's caption
                    "nested " + kEvil + " (run)",                     // a folder inside
                    "low_dynamic C1 rmse 0.899 < 2.538", "<b>C9</b>", "a & b"});
}

TEST(Report, HostileNamesOfASweepComeBackAsTextThroughAnHtmlParser) {
  const TempDir temp("report_hostile_sweep");
  const fs::path dir = temp.path() / ("sweep " + kEvil);
  WriteFile(dir / "sweep.json",
            R"({"hash": "0467926c7837ec32", "provenance": {"git": "a<b>", "mmbench": "0.1.0"},
                "sweep": {"axes": [{"key": "k\"<i>", "values": ["1'", "<2>"]}],
                          "controllers": ["C1", "C4"], "name": "s\"<x>", "scenario": "b&.yaml",
                          "seed": 7, "seeds": 2, "set": ["a=\"<b>\""]}, "total": 8})");
  WriteFile(dir / "summary.json", R"({"total": 8, "done": 8, "degraded": 1, "failed": 0})");
  WriteFile(dir / "tables" / (kFile + ".md"), "| k\"<i> | C1 |\n|---|---|\n| <2> | 'a&' |\n");
  WriteFile(dir / "tables" / (kFile + "2.csv"), "a<b>,\"c\"\"d\"\n'&',\"<td>\"\n");
  WriteFile(dir / "plots" / (kFile + ".png"), kPng);
  ExpectParsedBack(
      temp.path(), BuildReport(dir.string()),
      {"sweep sweep " + kEvil, "axis k\"<i>", "1', <2>", "a<b>", "s\"<x>", "b&.yaml", "a=\"<b>\"",
       kFile + ".md", "'a&'", kFile + "2.csv", "c\"d", "'&'", "<td>", "plots/" + kFile + ".png"});
}

TEST(Report, ClaimsCheckedWithoutClaimsTxt) {
  const TempDir temp("report_claims");
  WriteAblation(temp.path());
  fs::remove(temp.path() / "claims.txt");
  const std::string html = BuildReport(temp.path().string());
  EXPECT_TRUE(Has(html, "checked on summary.json"));
  EXPECT_TRUE(Has(html, "<td class=\"verdict pass\">PASS</td><td>(a)</td>"));
}

TEST(Report, RunWithVideo) {
  const TempDir temp("report_run");
  WriteFile(temp.path() / "metrics.json",
            R"({"status": {"state": "degraded", "reasons": ["joint 3 <fast>"]},
                "force": {"rmse": 1.5, "mae": null, "window": {"intervals": [[20.0, 50.0]]}},
                "provenance": {"git": "abc123", "scenario_hash": "fedcba9876543210"}})");
  const std::string mp4 = std::string(
                              "\0\0\0\x18"
                              "ftypisom",
                              12) +
                          "the rest of a video";
  WriteFile(temp.path() / "video.mp4", mp4);  // an MP4 by its first bytes: embedded
  WriteFile(temp.path() / "fake.webm", "not really a video");  // named, not embedded
  EXPECT_EQ(DetectFolderKind(temp.path().string()), FolderKind::kRun);
  const std::string html = BuildReport(temp.path().string());
  EXPECT_TRUE(Has(html, "<th>status</th><td>degraded</td>"));
  EXPECT_TRUE(Has(html, "<th>degraded</th><td>joint 3 &lt;fast&gt;</td>"));
  EXPECT_TRUE(Has(html, "<th>force.rmse</th><td>1.5</td>"));
  EXPECT_TRUE(Has(html, "<th>force.mae</th><td>n/a</td>"));
  EXPECT_TRUE(Has(html, "<th>force.window.intervals</th><td>[[20.0,50.0]]</td>"));
  EXPECT_TRUE(Has(html, "<video controls muted src=\"" + DataUri("video/mp4", mp4) + "\">"));
  EXPECT_TRUE(Has(html, "not embedded: its bytes are not those of a webm file"));
  EXPECT_FALSE(Has(html, DataUri("video/webm", "not really a video")));
  EXPECT_TRUE(Has(html, "fedcba9876543210"));
  ExpectSelfContained(html);
}

TEST(Report, ARunOpensWithItsHeadline) {
  // a run of mmbench run (its resolved scenario) and a run of an ablation (its folder names)
  const TempDir temp("report_headline");
  const std::string metrics =
      R"({"status": {"state": "ok"}, "force": {"rmse": 0.8125, "mae": 0.5, "sse": null}})";
  const fs::path run = temp.path() / "run", seed = temp.path() / "abl/runs/high_dynamic/C2/seed_3";
  WriteFile(run / "metrics.json", metrics);
  WriteFile(run / "scenario.resolved.yaml", "name: wipe\nseed: 7\ncontrol:\n  controller: C4\n");
  WriteFile(seed / "metrics.json", metrics);
  for (const auto& [dir, which] :
       {std::pair{run,
                  "<th>scenario</th><td>wipe</td></tr>\n<tr><th>controller</th><td>C4</td>"
                  "</tr>\n<tr><th>seed</th><td>7</td>"},
        std::pair{seed,
                  "<th>scenario</th><td>high_dynamic</td></tr>\n<tr><th>controller</th>"
                  "<td>C2</td></tr>\n<tr><th>seed</th><td>3</td>"}}) {
    const std::string html = BuildReport(dir.string());
    EXPECT_TRUE(Has(html, which)) << html;
    EXPECT_TRUE(Has(html, "<th>force RMSE</th><td>0.8125 N</td>")) << html;
    EXPECT_TRUE(Has(html, "<th>force MAE</th><td>0.5 N</td>"));
    EXPECT_TRUE(Has(html, "<th>force SSE (signed)</th><td>n/a (its window was not recorded)</td>"));
    // the headline before the dump of metrics.json
    EXPECT_LT(html.find("force RMSE"), html.find("force.rmse"));
  }
}

TEST(Report, AnAblationsFiguresComeInReadingOrderWithCaptions) {
  // plot_ablation.py's figures, and one of another name; the ablation's scenarios are
  // low_dynamic, high_dynamic
  const TempDir temp("report_figures");
  WriteAblation(temp.path());
  for (const char* name : {"base_low_dynamic", "degradation", "extra", "force_high_dynamic",
                           "motion_low_dynamic", "paired", "rmse_by_seed"}) {
    WriteFile(temp.path() / "figures" / (std::string(name) + ".png"), kPng + name);
  }
  const std::string html = BuildReport(temp.path().string());
  // force tracking first, scenario by scenario, the base's motion last but for the unknown one
  size_t at = 0;
  int number = 0;
  for (const auto& [name, caption] :
       {std::pair{"force_low_dynamic", "Force tracking in low_dynamic: "},
        std::pair{"force_high_dynamic", "Force tracking in high_dynamic: "},
        std::pair{"motion_low_dynamic", "Motion tracking in low_dynamic: "},
        std::pair{"degradation", "Force RMSE of every controller in low_dynamic and high_dynamic"},
        std::pair{"rmse_by_seed", "Force RMSE of every seed, per controller and scenario"},
        std::pair{"paired", "Paired differences: "},
        std::pair{"base_low_dynamic", "The mobile base&#39;s motion in low_dynamic: "},
        std::pair{"extra", ""}}) {
    const std::string figure = "<figure id=\"figure-figures/" + std::string(name) + ".png\">";
    const size_t found = html.find(figure);
    ASSERT_NE(found, std::string::npos) << name;
    EXPECT_GT(found, at) << name << " out of order";
    at = found;
    const std::string opening = "<figcaption>Figure " + std::to_string(++number) + ". " + caption;
    EXPECT_EQ(html.find(opening, found), html.find("<figcaption>", found)) << name;
  }
  EXPECT_TRUE(Has(html, "<figcaption>Figure 8. figures/extra.png</figcaption>"));
}

TEST(Report, ARunsFiguresFollowItsHeadline) {
  // plot_run.py's figure before the composite, both before the dump of metrics.json
  const TempDir temp("report_run_figures");
  WriteFile(temp.path() / "metrics.json", R"({"status": {"state": "ok"}, "force": {"rmse": 1}})");
  WriteFile(temp.path() / "composite.png", kPng + "c");
  WriteFile(temp.path() / "run.png", kPng + "r");
  const std::string html = BuildReport(temp.path().string());
  const size_t run = html.find("<figcaption>Figure 1. The run over time (scripts/plot_run.py)");
  const size_t composite =
      html.find("<figcaption>Figure 2. The robot at the composite&#39;s instants");
  ASSERT_NE(run, std::string::npos) << html;
  ASSERT_NE(composite, std::string::npos) << html;
  EXPECT_LT(html.find("<th>force RMSE</th>"), run);
  EXPECT_LT(composite, html.find("<th>force.rmse</th>"));
}

TEST(Report, Sweep) {
  const TempDir temp("report_sweep");
  WriteFile(temp.path() / "sweep.json",
            R"({"hash": "0467926c7837ec32", "provenance": {"git": "abc", "mmbench": "0.1.0"},
                "sweep": {"axes": [{"key": "wall.stiffness", "values": ["1000", "5000"]}],
                          "controllers": ["C1", "C4"], "name": "smoke", "scenario": "base.yaml",
                          "seed": 7, "seeds": 2, "set": []}, "total": 8})");
  WriteFile(temp.path() / "summary.json", R"({"total": 8, "done": 8, "degraded": 1, "failed": 0})");
  WriteFile(
      temp.path() / "tables/wall.stiffness.md",
      "# smoke: wall.stiffness\n\n| wall.stiffness | C1 |\n|---|---|\n| 1000 | 0.5 ± 0.1 |\n");
  WriteFile(temp.path() / "tables/wall.stiffness.csv", "wall.stiffness,C1\n1000,0.5\n");
  WriteFile(temp.path() / "plots/force.rmse_vs_wall.stiffness.png", kPng);
  EXPECT_EQ(DetectFolderKind(temp.path().string()), FolderKind::kSweep);
  const std::string html = BuildReport(temp.path().string());
  EXPECT_TRUE(Has(html, "<th>axis wall.stiffness</th><td>1000, 5000</td>"));
  EXPECT_TRUE(Has(html, "8 total, 8 done, 1 degraded, 0 failed"));
  EXPECT_TRUE(Has(html, "<td>1000</td><td>0.5 ± 0.1</td>"));
  EXPECT_TRUE(Has(html, DataUri("image/png", kPng)));
  EXPECT_TRUE(Has(html, "0467926c7837ec32"));
  ExpectSelfContained(html);
}

TEST(Report, CommandWritesThePage) {
  const TempDir temp("report_cli");
  WriteAblation(temp.path() / "ablation");
  const auto outcome = RunMmbench("report " + (temp.path() / "ablation").string());
  ASSERT_EQ(outcome.code, 0) << outcome.output;
  const std::string html = ReadFile(temp.path() / "ablation/report.html");
  EXPECT_TRUE(Has(html, "<td>C1</td><td>0.899 (64.6%)</td>"));

  const fs::path out = temp.path() / "pages/ablation.html";
  ASSERT_EQ(
      RunMmbench("report " + (temp.path() / "ablation").string() + " --out " + out.string()).code,
      0);
  EXPECT_EQ(ReadFile(out), html);
}

TEST(Report, NotAnOutputFolderIsRefused) {
  const TempDir temp("report_bad");
  const fs::path empty = temp.path() / "empty";
  WriteFile(empty / "notes.txt", "not an output");
  EXPECT_THROW(BuildReport(empty.string()), InputError);
  for (const fs::path& dir : {empty, temp.path() / "no_such_folder", empty / "notes.txt"}) {
    const auto outcome = RunMmbench("report " + dir.string());
    EXPECT_EQ(outcome.code, 2) << outcome.output;
    EXPECT_TRUE(Has(outcome.output, dir.string())) << outcome.output;
    EXPECT_FALSE(fs::exists(dir / "report.html"));
  }
  EXPECT_TRUE(Has(RunMmbench("report " + empty.string()).output, "not an mmbench output folder"));
  const fs::path out = temp.path() / "out/report.html";
  EXPECT_EQ(RunMmbench("report " + empty.string() + " --out " + out.string()).code, 2);
  EXPECT_FALSE(fs::exists(temp.path() / "out"));

  // a summary.json or sweep.json that mmbench did not write: exit 2 naming it
  WriteFile(temp.path() / "ablation/summary.json", "{\"runs\": 3}");
  WriteFile(temp.path() / "sweep/sweep.json", "{\"sweep\": {\"name\": 3}}");
  WriteFile(temp.path() / "run/metrics.json", "[1, 2");
  for (const std::string file : {"ablation/summary.json", "sweep/sweep.json", "run/metrics.json"}) {
    const fs::path dir = (temp.path() / file).parent_path();
    const auto outcome = RunMmbench("report " + dir.string());
    EXPECT_EQ(outcome.code, 2) << outcome.output;
    EXPECT_TRUE(Has(outcome.output, (temp.path() / file).string())) << outcome.output;
    EXPECT_FALSE(fs::exists(dir / "report.html"));
  }
}

}  // namespace
}  // namespace mmbench
