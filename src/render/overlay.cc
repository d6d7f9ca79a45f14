#include "render/overlay.h"

#include <cmath>
#include <cstdio>

#include "render/task_arrows.h"

namespace mmbench {

double MeasuredNormalForce(const mjModel* m, const SceneIndex& index, const mjData* d) {
  const mjtNum* f_S = d->sensordata + index.flange_force;
  const mjtNum* R_IS = d->site_xmat + 9 * index.site_flange;
  const double m_tool = m->body_mass[index.body_tool];
  // row y of R_IS f_S, plus the tool's weight along y
  double f_y = m_tool * m->opt.gravity[1];
  for (int c = 0; c < 3; ++c) f_y += R_IS[3 + c] * f_S[c];
  return f_y;
}

OverlayText FrameOverlay(const mjModel* m, const SceneIndex& index, const mjData* d,
                         const TaskReference& reference, const std::string& controller) {
  // forces to 0.01 N, a sensor's noise below that shown as 0 rather than -0.00
  const auto shown = [](double f) { return std::abs(f) < 0.005 ? 0.0 : f; };
  char values[256];
  std::snprintf(values, sizeof(values), "%.3f s\n%s\n%.2f N\n%.2f N", d->time, controller.c_str(),
                shown(reference.f(1)), shown(MeasuredNormalForce(m, index, d)));
  const ArrowLegend legend = TaskArrowLegend();
  return {std::string("time\ncontroller\ndesired normal force\nmeasured normal force\n") +
              legend.labels,
          std::string(values) + "\n" + legend.values};
}

}  // namespace mmbench
