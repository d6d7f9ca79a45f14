// Test support: an ablation of made-up scores with the paper's Table sim_table numbers, 2 seeds.
#pragma once

#include "batch/ablation.h"

namespace mmbench::testing {

// C1's high-dynamic force RMSE is `c1_high_rmse` (the paper's is 1.77); with `diverge_c2`, seed 2
// of C2 on high_dynamic diverged.
Ablation Synthetic(double c1_high_rmse, bool diverge_c2);

}  // namespace mmbench::testing
