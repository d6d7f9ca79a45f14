// A full disk, for the tests (LD_PRELOAD): once MMBENCH_TEST_DISK_BYTES bytes are written to
// regular files in all, write() and writev() fail with ENOSPC. With MMBENCH_TEST_DISK_AT_CLOSE=1
// those writes seem to succeed and close() fails instead, as on a file system that allocates
// late (NFS, quotas). Without MMBENCH_TEST_DISK_BYTES nothing changes.
#include <dlfcn.h>
#include <errno.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace {

std::atomic<long long> written{0};
constexpr int kFds = 4096;
std::atomic<bool> lost[kFds];  // files whose data a late-allocating disk lost: close fails

long long Budget() {
  static const long long budget = [] {
    const char* bytes = std::getenv("MMBENCH_TEST_DISK_BYTES");
    return bytes ? std::atoll(bytes) : -1;
  }();
  return budget;
}

bool AtClose() {
  static const bool at_close = [] {
    const char* v = std::getenv("MMBENCH_TEST_DISK_AT_CLOSE");
    return v && std::strcmp(v, "1") == 0;
  }();
  return at_close;
}

// whether `n` more bytes to `fd` overflow the disk; then either errno is ENOSPC (true) or the
// file is marked lost and the write is to be pretended
bool Refuse(int fd, size_t n, bool* pretend) {
  struct stat st;
  *pretend = false;
  if (Budget() < 0 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  if (written.fetch_add(static_cast<long long>(n)) + static_cast<long long>(n) <= Budget()) {
    return false;
  }
  if (AtClose() && fd < kFds) {
    lost[fd] = true;
    *pretend = true;
  } else {
    errno = ENOSPC;
  }
  return true;
}

template <class F>
F Next(const char* name) {
  return reinterpret_cast<F>(dlsym(RTLD_NEXT, name));
}

}  // namespace

extern "C" ssize_t write(int fd, const void* buffer, size_t n) {
  static const auto real = Next<ssize_t (*)(int, const void*, size_t)>("write");
  bool pretend = false;
  if (Refuse(fd, n, &pretend)) return pretend ? static_cast<ssize_t>(n) : -1;
  return real(fd, buffer, n);
}

extern "C" ssize_t writev(int fd, const struct iovec* iov, int count) {
  static const auto real = Next<ssize_t (*)(int, const struct iovec*, int)>("writev");
  size_t n = 0;
  for (int i = 0; i < count; ++i) n += iov[i].iov_len;
  bool pretend = false;
  if (Refuse(fd, n, &pretend)) return pretend ? static_cast<ssize_t>(n) : -1;
  return real(fd, iov, count);
}

extern "C" int close(int fd) {
  static const auto real = Next<int (*)(int)>("close");
  const bool was_lost = fd >= 0 && fd < kFds && lost[fd].exchange(false);
  const int result = real(fd);
  if (was_lost && result == 0) {
    errno = ENOSPC;
    return -1;
  }
  return result;
}
