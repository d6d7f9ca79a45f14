#include "controllers/task_control_params.h"

#include <stdexcept>
#include <tuple>

#include "controllers/filters.h"

namespace mmbench {

std::vector<ParamProblem> TaskControlConfig::CrossCheck(const SectionFacts& facts) const {
  std::vector<ParamProblem> problems;
  const Discretization method = ParseDiscretization(discretization);
  for (const auto& [name, tfs, scale] : {std::tuple{"G_f2", &G_f2, G_f2_bandwidth_scale},
                                         std::tuple{"G_f1", &G_f1, G_f1_bandwidth_scale}}) {
    for (size_t i = 0; i < tfs->size(); ++i) {
      try {
        const ContinuousTf tf = FrequencyScaled({(*tfs)[i].num, (*tfs)[i].den}, scale);
        DiscreteFilter::FromContinuous(tf, facts.control_period, method);
        DiscreteFilter::FromContinuous(TimesS(tf), facts.control_period, method);
      } catch (const std::invalid_argument& e) {
        problems.push_back({std::string(name) + "[" + std::to_string(i) + "]", e.what()});
      }
    }
  }
  return problems;
}

}  // namespace mmbench
