#include "report/folder.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <system_error>

#include "config/problems.h"
#include "config/read_file.h"
#include "record/write_file.h"

namespace mmbench::report {

using nlohmann::json;

std::string ReadBytes(const fs::path& path) {
  std::optional<std::string> bytes = ReadFileText(path.string());
  if (!bytes) throw InputError({path.string(), 0, 0}, "", "cannot read");
  return std::move(*bytes);
}

json ReadJson(const fs::path& path) {
  try {
    return json::parse(ReadBytes(path));
  } catch (const json::exception& e) {
    throw InputError({path.string(), 0, 0}, "", std::string("not JSON: ") + e.what());
  }
}

bool IsFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

std::string Extension(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::vector<fs::path> FilesIn(const fs::path& dir, const std::vector<std::string>& extensions) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const fs::path& p = it->path();
    if (IsFile(p) && std::count(extensions.begin(), extensions.end(), Extension(p)) &&
        !IsTemporaryFile(p.filename().string())) {
      files.push_back(p);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string Relative(const fs::path& path, const fs::path& dir) {
  return path.lexically_relative(dir).generic_string();
}

std::vector<fs::path> Videos(const fs::path& dir) {
  std::vector<fs::path> videos;
  std::error_code ec;
  for (fs::recursive_directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string ext = Extension(it->path());
    if ((ext == ".mp4" || ext == ".webm") && IsFile(it->path()) &&
        !IsTemporaryFile(it->path().filename().string())) {
      videos.push_back(it->path());
    }
  }
  std::sort(videos.begin(), videos.end());
  return videos;
}

}  // namespace mmbench::report
