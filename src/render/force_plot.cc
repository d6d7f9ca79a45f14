#include "render/force_plot.h"

#include <algorithm>
#include <cstdio>

namespace mmbench {

mjrRect ForcePlotViewport(int width, int height, bool top) {
  const int w = std::min(width / 2, 640), h = std::min(height / 3, 300);
  return {width - w, top ? height - h : 0, w, h};
}

ForcePlot::ForcePlot(const std::string& controller, double window)
    : window_(window), figure_(std::make_unique<mjvFigure>()) {
  mjvFigure& f = *figure_;
  mjv_defaultFigure(&f);
  std::snprintf(f.title, sizeof(f.title), "%s: normal force (N)", controller.c_str());
  std::snprintf(f.xlabel, sizeof(f.xlabel), "time (s)");
  std::snprintf(f.linename[0], sizeof(f.linename[0]), "desired");
  std::snprintf(f.linename[1], sizeof(f.linename[1]), "measured");
  const float desired[3] = {0.3f, 0.6f, 1.0f}, measured[3] = {1.0f, 0.45f, 0.2f};
  std::copy(desired, desired + 3, f.linergb[0]);
  std::copy(measured, measured + 3, f.linergb[1]);
  f.figurergba[3] = 0.5f;
  f.flg_extend = 0;  // the ranges are set at each draw, to round ticks
  f.flg_legend = 1;
}

void ForcePlot::Add(double t, double desired, double measured) {
  while (!samples_.empty() && samples_.back().t >= t) samples_.pop_back();
  samples_.push_back({t, desired, measured});
  while (samples_.front().t < t - window_) samples_.pop_front();
}

void ForcePlot::SetAxis(const NiceAxis& axis, int which) {
  mjvFigure& f = *figure_;
  f.range[which][0] = static_cast<float>(axis.lo);
  f.range[which][1] = static_cast<float>(axis.hi);
  f.gridsize[which] = axis.intervals + 1;
  char* format = which == 0 ? f.xformat : f.yformat;
  std::snprintf(format, sizeof(f.xformat), "%s", axis.format.c_str());
}

void ForcePlot::Draw(const mjrRect& viewport, const mjrContext& gl) {
  mjvFigure& f = *figure_;
  // at most mjMAXLINEPNT points a line: every n-th sample
  const size_t n = samples_.size();
  const size_t every = n / mjMAXLINEPNT + 1;
  int points = 0;
  for (size_t i = 0; i < n; i += every, ++points) {
    const Sample& s = samples_[i];
    f.linedata[0][2 * points] = f.linedata[1][2 * points] = static_cast<float>(s.t);
    f.linedata[0][2 * points + 1] = static_cast<float>(s.desired);
    f.linedata[1][2 * points + 1] = static_cast<float>(s.measured);
  }
  f.linepnt[0] = f.linepnt[1] = points;
  // round ticks: the time axis over the window, the force axis over the samples shown and 0
  const double last = n ? samples_.back().t : 0.0;
  double low = 0.0, high = 0.0;
  for (const Sample& s : samples_) {
    low = std::min({low, s.desired, s.measured});
    high = std::max({high, s.desired, s.measured});
  }
  SetAxis(MakeNiceAxis(std::max(0.0, last - window_), std::max(window_, last), 6), 0);
  SetAxis(MakeNiceAxis(low, high, std::clamp(viewport.height / 60, 2, 5)), 1);  // 60 px a tick
  mjr_figure(viewport, &f, &gl);
}

}  // namespace mmbench
