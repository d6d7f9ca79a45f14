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

// a temporary file's name beside `path`, whose folders it creates
std::string TemporaryBeside(const std::string& path) {
  const fs::path target(path);
  std::error_code ec;
  if (!target.parent_path().empty()) fs::create_directories(target.parent_path(), ec);
  if (ec) Fail(path, ec.value());
  // unique per process and call: threads write files of their own at once
  static std::atomic<unsigned> counter{0};
  return (target.parent_path() / ("." + target.filename().string() + kTemporary +
                                  std::to_string(getpid()) + "-" + std::to_string(counter++)))
      .string();
}

// all of `text` to `fd`, or a throw naming `path`
void WriteAll(int fd, const std::string& text, const std::string& path) {
  for (size_t done = 0; done < text.size();) {
    const ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n > 0) {
      done += static_cast<size_t>(n);
    } else if (n < 0 && errno != EINTR) {
      Fail(path, errno);
    } else if (n == 0) {
      Fail(path, EIO);
    }
  }
}

// a new temporary file for writing, or a throw naming `path`
int CreateTemporary(const std::string& tmp, const std::string& path) {
  const int fd = open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) Fail(path, errno);
  return fd;
}

}  // namespace

AtomicFile::AtomicFile(const std::string& path)
    : path_(path), tmp_(TemporaryBeside(path)), fd_(CreateTemporary(tmp_, path)) {}

AtomicFile::~AtomicFile() {
  if (fd_ < 0) return;
  close(fd_);
  unlink(tmp_.c_str());
}

void AtomicFile::Write(const std::string& text) { WriteAll(fd_, text, path_); }

void AtomicFile::Commit() {
  const int fd = fd_;
  fd_ = -1;
  int error = close(fd) != 0 ? errno : 0;
  if (!error && rename(tmp_.c_str(), path_.c_str()) != 0) error = errno;
  if (error) {
    unlink(tmp_.c_str());
    Fail(path_, error);
  }
}

void WriteFileAtomic(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.Write(text);
  file.Commit();
}

ScratchFile::ScratchFile(const std::string& path)
    : path_(path), tmp_(TemporaryBeside(path)), fd_(CreateTemporary(tmp_, path)) {}

ScratchFile::~ScratchFile() {
  if (fd_ >= 0) close(fd_);
  in_.close();
  unlink(tmp_.c_str());
}

void ScratchFile::Write(const std::string& text) {
  pending_ += text;
  if (pending_.size() < (1u << 16)) return;
  WriteAll(fd_, pending_, path_);
  pending_.clear();
}

std::istream& ScratchFile::Read() {
  WriteAll(fd_, pending_, path_);
  pending_.clear();
  const int fd = fd_;
  fd_ = -1;
  if (close(fd) != 0) Fail(path_, errno);
  in_.open(tmp_, std::ios::binary);
  if (!in_) Fail(path_, errno ? errno : EIO);
  return in_;
}

bool IsTemporaryFile(const std::string& name) { return name.find(kTemporary) != std::string::npos; }

}  // namespace mmbench
