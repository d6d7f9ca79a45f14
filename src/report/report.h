// mmbench report: one self-contained HTML page of an output folder (an ablation, a sweep, a run
// or a coupling validation): its tables, the claims with their verdicts, its figures and videos
// embedded as data: URIs, and its provenance. The page loads nothing from outside itself.
#pragma once

#include <string>

namespace mmbench {

enum class FolderKind { kAblation, kSweep, kRun, kCoupling };

// "ablation", "sweep", "run", "coupling"
std::string FolderKindName(FolderKind kind);

// What `dir` holds: sweep.json (a sweep), summary.json (an ablation), coupling.json (a coupling
// validation) or metrics.json (a run). Throws InputError naming `dir` when it holds none of them
// or is not a folder.
FolderKind DetectFolderKind(const std::string& dir);

// The page of `dir`; throws InputError naming the file that is not what its kind needs.
std::string BuildReport(const std::string& dir);

// Writes BuildReport(dir) to `out` atomically (record/write_file.h); nothing when it throws.
void WriteReport(const std::string& dir, const std::string& out);

}  // namespace mmbench
