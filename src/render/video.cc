#include "render/video.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace mmbench {

bool OnPath(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const std::string file = (dir.empty() ? "." : dir) + "/" + program;
    if (access(file.c_str(), X_OK) == 0) return true;
  }
  return false;
}

void EncodeVideo(const std::string& frame_pattern, double fps, const std::string& mp4) {
  // ffmpeg -framerate FPS -i PATTERN ... MP4, quiet but for errors, never reading stdin
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%g", fps);
  std::vector<std::string> args = {"ffmpeg", "-nostdin", "-y", "-loglevel", "error"};
  args.insert(args.end(), {"-framerate", rate, "-i", frame_pattern});
  args.insert(args.end(), {"-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", mp4});
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  // run it and wait
  pid_t pid = 0;
  if (const int error = posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ)) {
    throw std::runtime_error(std::string("cannot start ffmpeg: ") + std::strerror(error));
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      throw std::runtime_error(std::string("waiting for ffmpeg: ") + std::strerror(errno));
    }
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error("ffmpeg failed to make " + mp4 + " from " + frame_pattern);
  }
}

}  // namespace mmbench
