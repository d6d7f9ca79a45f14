#include "render/composite.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "render/nice_axis.h"

namespace mmbench {
namespace {

// `t` in seconds, as short as it is exact: "12.5"
std::string Seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%g", t);
  return text;
}

}  // namespace

std::vector<double> CompositeInstants(double from, double to, int count) {
  if (count <= 1 || !(to > from)) return {to};
  // whole multiples of the round step q: the first n0, then every k
  constexpr double kSlack = 1e-9;
  const double even = (to - from) / (count - 1);
  const double q = NiceStep(even / 10.0);
  const double n0 = std::ceil(from / q - kSlack);
  double k = std::floor(even / q + kSlack);
  if ((n0 + (count - 1) * k) * q > to + kSlack * q) k -= 1.0;  // the first rounded up by < q
  std::vector<double> instants;
  for (int i = 0; i < count; ++i) instants.push_back((n0 + i * k) * q);
  return instants;
}

CompositeCapture::CompositeCapture(const mjModel* m, const SceneIndex& index, PictureModel& picture,
                                   std::vector<double> times)
    : model_(m),
      picture_(&picture),
      robot_(m->body_rootid[index.body_tool]),
      times_(std::move(times)),
      tolerance_(1e-6 * m->opt.timestep) {
  std::sort(times_.begin(), times_.end());
}

void CompositeCapture::OnStep(const mjData* d, const TaskReference&) {
  // the first step at or after the next instant; instants closer than a step share it
  while (states_.size() < times_.size() && d->time >= times_[states_.size()] - tolerance_) {
    states_.emplace_back(mj_makeData(model_));
    mj_copyData(states_.back().get(), model_, d);
  }
}

double CompositeCapture::Top(const mjData* d) const {
  double top = 0.0;
  for (int g = 0; g < model_->ngeom; ++g) {
    if (model_->body_rootid[model_->geom_bodyid[g]] != robot_) continue;
    top = std::max(top, d->geom_xpos[3 * g + 2] + model_->geom_rbound[g]);
  }
  return top;
}

CameraView CompositeCapture::FramingView(int width, int height) const {
  // the box around the bounding spheres of the robot's geoms at every instant, and the labels
  // above them (their text about 0.1 m high)
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::array<double, 3> lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (const auto& d : states_) {
    for (int g = 0; g < model_->ngeom; ++g) {
      if (model_->body_rootid[model_->geom_bodyid[g]] != robot_) continue;
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], d->geom_xpos[3 * g + i] - model_->geom_rbound[g]);
        hi[i] = std::max(hi[i], d->geom_xpos[3 * g + i] + model_->geom_rbound[g]);
      }
    }
    hi[2] = std::max(hi[2], Top(d.get()) + kLabelAbove + 0.1);
  }

  // MuJoCo's free camera: forward, up and right from azimuth and elevation
  CameraView view;
  view.lookat = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  view.azimuth = kAzimuth;
  view.elevation = kElevation;
  const double az = kAzimuth * M_PI / 180.0, el = kElevation * M_PI / 180.0;
  const std::array<double, 3> forward = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                         std::sin(el)};
  const std::array<double, 3> up = {-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az),
                                    std::cos(el)};
  const std::array<double, 3> right = {forward[1] * up[2] - forward[2] * up[1],
                                       forward[2] * up[0] - forward[0] * up[2],
                                       forward[0] * up[1] - forward[1] * up[0]};
  const auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };

  // back from the box's centre until every corner of the box is inside the view
  const double tan_up = std::tan(0.5 * model_->vis.global.fovy * M_PI / 180.0);
  const double tan_right = tan_up * width / height;
  double distance = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    std::array<double, 3> p{};
    for (int i = 0; i < 3; ++i) p[i] = ((corner >> i) & 1 ? hi[i] : lo[i]) - view.lookat[i];
    const double ahead = dot(p, forward);
    distance = std::max({distance, std::abs(dot(p, right)) / tan_right - ahead,
                         std::abs(dot(p, up)) / tan_up - ahead});
  }
  view.distance = 1.05 * distance;
  return view;
}

void CompositeCapture::Draw(int width, int height, Image& out) const {
  if (states_.empty()) throw std::logic_error("composite: no instant was reached");

  // the last instant solid, with every element of the scene (each state drawn in the picture
  // model; the view frames the physics model's geoms)
  const int n = instants_taken();
  const mjModel* drawn = picture_->model();
  FrameRenderer renderer(drawn, width, height, 1000 + n * (drawn->ngeom + 1));
  renderer.SetView(FramingView(width, height));
  renderer.SetState(picture_->Sync(states_.back().get()));

  // the earlier ones as ghosts of the robot, from faint to half solid
  for (int i = 0; i < n - 1; ++i) {
    const float alpha = 0.2f + 0.4f * static_cast<float>(i) / std::max(1, n - 2);
    renderer.AddGhost(picture_->Sync(states_[i].get()), robot_, alpha);
  }

  // each instant's time above the robot
  std::string instants;
  for (int i = 0; i < n; ++i) {
    const mjData* d = states_[i].get();
    const double* p = d->xpos + 3 * robot_;
    renderer.AddLabel({p[0], p[1], Top(d) + kLabelAbove}, "t = " + Seconds(times_[i]) + " s");
    instants += (i > 0 ? ", " : "") + Seconds(times_[i]);
  }
  renderer.Draw("instants", instants + " s (earlier: fainter)", out);
}

}  // namespace mmbench
