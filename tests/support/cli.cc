#include "support/cli.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <system_error>

namespace mmbench::testing {

namespace fs = std::filesystem;

Outcome RunMmbench(const std::string& args, const std::string& env) {
  const std::string command = env + " " + MMBENCH_BINARY + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string output;
  char buffer[4096];
  while (size_t n = fread(buffer, 1, sizeof(buffer), pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

void WriteFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TempDir::TempDir(const std::string& name, bool create)
    : path_(fs::temp_directory_path() / ("mmbench_test_" + name + "_" + std::to_string(getpid()))) {
  fs::remove_all(path_);
  if (create) fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace mmbench::testing
