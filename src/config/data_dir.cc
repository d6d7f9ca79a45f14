#include "config/data_dir.h"

#include <dlfcn.h>

#include <filesystem>

namespace mmbench {

const std::string& DataDir() {
  static const std::string dir = [] {
    namespace fs = std::filesystem;
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&DataDir), &info) && info.dli_fname) {
      std::error_code error;
      const fs::path lib = fs::canonical(info.dli_fname, error);
      const fs::path installed = (lib.parent_path() / MMBENCH_DATA_FROM_LIB).lexically_normal();
      if (!error && fs::exists(installed / "models" / "scene.xml", error)) {
        return installed.string();
      }
    }
    return std::string(MMBENCH_SOURCE_DIR);
  }();
  return dir;
}

}  // namespace mmbench
