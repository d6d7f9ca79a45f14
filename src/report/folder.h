// Reading an output folder for its report: whole files, JSON, the files of a kind in a folder.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mmbench::report {

namespace fs = std::filesystem;

// The bytes of `path`; throws InputError naming it when it cannot be read.
std::string ReadBytes(const fs::path& path);
// The JSON of `path`; throws InputError naming it when it is not JSON.
nlohmann::json ReadJson(const fs::path& path);
bool IsFile(const fs::path& path);
// The extension of `path`, lower case, with its dot.
std::string Extension(const fs::path& path);
// The files of `dir` (not below it) with one of `extensions`, sorted by name; no temporary file
// of record/write_file.h.
std::vector<fs::path> FilesIn(const fs::path& dir, const std::vector<std::string>& extensions);
// Every .mp4 and .webm under `dir`, at any depth, sorted by path.
std::vector<fs::path> Videos(const fs::path& dir);
// `path` relative to `dir`, for captions.
std::string Relative(const fs::path& path, const fs::path& dir);

}  // namespace mmbench::report
