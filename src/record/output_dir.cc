#include "record/output_dir.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

namespace mmbench {

namespace fs = std::filesystem;

OutputDir::OutputDir(std::string path) : final_(std::move(path)) {
  const fs::path target = fs::path(final_).lexically_normal();
  staging_ = (target.parent_path() /
              ("." + target.filename().string() + ".partial-" + std::to_string(getpid())))
                 .string();
  fs::create_directories(staging_);
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ignored;
    fs::remove_all(staging_, ignored);
  }
}

std::string OutputDir::File(const std::string& name) const {
  const fs::path path = fs::path(staging_) / name;
  fs::create_directories(path.parent_path());
  return path.string();
}

void OutputDir::Commit() {
  if (!fs::exists(final_)) {
    fs::rename(staging_, final_);
  } else {
    for (const fs::directory_entry& e : fs::directory_iterator(staging_)) {
      const fs::path target = fs::path(final_) / e.path().filename();
      if (fs::is_directory(target)) fs::remove_all(target);
      fs::rename(e.path(), target);
    }
    fs::remove(staging_);
  }
  committed_ = true;
}

}  // namespace mmbench
