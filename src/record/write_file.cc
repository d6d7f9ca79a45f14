#include "record/write_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace mmbench {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTemporary = ".mmbench-tmp-";

[[noreturn]] void Fail(const std::string& path, int error) {
  throw std::runtime_error("cannot write " + path + ": " + std::strerror(error));
}

}  // namespace

void WriteFileAtomic(const std::string& path, const std::string& text) {
  const fs::path target(path);
  std::error_code ec;
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), ec);
  if (ec) Fail(path, ec.value());
  // unique per process and call: threads write files of their own at once
  static std::atomic<unsigned> counter{0};
  const fs::path tmp =
      target.parent_path() / ("." + target.filename().string() + kTemporary +
                              std::to_string(getpid()) + "-" + std::to_string(counter++));
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, errno);
  int error = 0;
  for (size_t done = 0; done < text.size() && !error;) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && errno != EINTR) {
      error = errno;
    } else if (n == 0) {
      error = EIO;
    }
  }
  if (close(fd) != 0 && !error) error = errno;
  if (!error && rename(tmp.c_str(), path.c_str()) != 0) error = errno;
  if (error) {
    unlink(tmp.c_str());
    Fail(path, error);
  }
}

bool IsTemporaryFile(const std::string& name) { return name.find(kTemporary) != std::string::npos; }

}  // namespace mmbench
