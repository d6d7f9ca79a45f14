#include "scene/compiled_scenes.h"

#include "config/problems.h"

namespace mmbench {

mjModel* CompileScene(const std::string& path) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) {
    throw InputError({path, 0, 0}, "", std::string("MuJoCo cannot load the scene: ") + error);
  }
  return m;
}

std::shared_ptr<const mjModel> CompiledScenes::Of(const std::string& path) {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::shared_ptr<const mjModel>& m = models_[path];
  if (!m)
    m.reset(CompileScene(path), [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
  return m;
}

}  // namespace mmbench
