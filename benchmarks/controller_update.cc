// Times Controller::Update of every registered controller: mean, 99th percentile and worst case
// over many calls on a random walk of states around the start pose. A benchmark, not a test:
//   build/benchmarks/controller_update [calls]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "controllers/registry.h"
#include "scenario/load.h"
#include "scene/scene.h"
#include "sim/episode.h"
#include "sim/run_scenario.h"

int main(int argc, char** argv) {
  using namespace mmbench;
  const int calls = argc > 1 ? std::stoi(argv[1]) : 100000;
  const Scenario s = LoadScenarioText("", "<defaults>", ".");
  const Scene scene(s);
  const NominalModel nominal = MakeNominalModel(s);
  const ControllerContext context = MakeControllerContext(scene, nominal, s);

  std::printf("%-10s %10s %10s %10s  (microseconds per update, %d calls)\n", "controller", "mean",
              "p99", "max", calls);
  for (const std::string& id : ControllerIds()) {
    const std::unique_ptr<Controller> controller = MakeController(id, s);
    controller->Configure(context);
    MeasuredState state;
    state.Resize(6);
    state.q = context.q_initial;
    controller->Reset(state);
    TaskReference reference;
    reference.p << 0.2, 0.43, 0.8;
    reference.K_f(1) = 5.0;
    reference.f(1) = 5.0;
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(6);
    std::mt19937_64 rng(1);
    std::normal_distribution<double> step(0.0, 1e-3);
    std::vector<double> us(calls);
    double checksum = 0.0;
    for (int k = 0; k < calls; ++k) {
      for (int i = 0; i < 6; ++i) {
        state.q(i) += step(rng);
        state.qd(i) = 10.0 * step(rng);
        state.F_S(i) = 100.0 * step(rng);
      }
      state.base.V_IB(0) = 0.2 + step(rng);
      const auto t0 = std::chrono::steady_clock::now();
      controller->Update(state, reference, tau);
      const auto t1 = std::chrono::steady_clock::now();
      us[k] = std::chrono::duration<double, std::micro>(t1 - t0).count();
      checksum += tau(0);
    }
    double mean = 0.0;
    for (double u : us) mean += u / calls;
    std::sort(us.begin(), us.end());
    std::printf("%-10s %10.2f %10.2f %10.2f%s\n", id.c_str(), mean, us[calls * 99 / 100], us.back(),
                checksum == checksum ? "" : " (non-finite output)");
  }
  return 0;
}
