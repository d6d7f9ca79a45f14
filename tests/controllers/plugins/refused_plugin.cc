// Plug-ins that mmbench must refuse, one per REFUSED_* definition
// (tests/controllers/plugin_test.cc).
#include "controllers/plugin.h"

namespace {

struct Gains {
  double kp = 1.0;
  template <class V>
  void Visit(V& v) {
    v.Field("kp", kp, "a gain");
  }
};

std::unique_ptr<mmbench::Controller> None(const mmbench::ParamSections&) { return nullptr; }

}  // namespace

#if defined(REFUSED_OTHER_ABI)
extern "C" int mmbench_plugin_abi() { return mmbench::kPluginAbi + 1; }
extern "C" void mmbench_plugin_register(mmbench::ControllerRegistrar& r) {
  r.AddController("other_abi", "", None);
}
#else
MMBENCH_PLUGIN(r) {
#if defined(REFUSED_SCENARIO_KEY)
  r.AddSection<Gains>("task", "takes the name of the scenario's task");
  r.AddController("takes_task", "", None);
#elif defined(REFUSED_BUILT_IN_ID)
  r.AddController("C1", "takes the name of a built-in controller", None);
#elif defined(REFUSED_UNSAFE_ID)
  r.AddController("../escape", "a name that is no file name", None);
#elif defined(REFUSED_NO_CONTROLLER)
  r.AddSection<Gains>("lonely", "a section of no controller");
#elif defined(REFUSED_BAD_TUNING)
  r.AddSection<Gains>("tuned", "");
  r.AddController("tuned", "", None, {{"tuned.kp", {}, 0.0, 10.0, true, "log from 0"}});
#elif defined(REFUSED_THROWS)
  r.AddSection<Gains>("thrower", "");
  r.AddSection<Gains>("thrower", "twice");
  r.AddController("thrower", "", None);
#endif
}
#endif
