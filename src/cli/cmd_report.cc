// mmbench report DIR [--out FILE]: one self-contained HTML page of an output folder.
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "report/report.h"

namespace mmbench {

void SetupReportCommand(CLI::App& app) {
  struct Options {
    std::string dir, out;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "write one self-contained HTML page of an output folder (ablation, sweep, run or coupling): "
      "its tables, claims and verdicts, figures, videos and provenance, loading nothing from "
      "outside the file");
  cmd->add_option("dir", o->dir, "output folder of mmbench ablation, sweep, run or coupling")
      ->required();
  cmd->add_option("--out", o->out, "the HTML file to write (default DIR/report.html)");
  cmd->callback([o] {
    const std::string out = o->out.empty() ? o->dir + "/report.html" : o->out;
    WriteReport(o->dir, out);
    std::cerr << "mmbench report: " << FolderKindName(DetectFolderKind(o->dir)) << ' ' << o->dir
              << "; wrote " << out << '\n';
  });
}

}  // namespace mmbench
