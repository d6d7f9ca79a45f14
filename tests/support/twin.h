// Test support: the default scenario, and a URDF twin of the MJCF arm (its exact parameters),
// so that KDL and MuJoCo can be compared term by term.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "model/nominal_model.h"
#include "scenario/scenario.h"
#include "scene/scene.h"

namespace mmbench::testing {

// The built-in defaults (models/ of this tree), with `overrides` ("key=value") applied.
Scenario DefaultScenario(const std::vector<std::string>& overrides = {});

// URDF text of the scene's arm, from body arm_base (link base_link) to site tool_center (link
// tool_center), with every MuJoCo body pose, joint axis and inertia copied exactly.
std::string TwinUrdf(const Scene& scene);

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// New data of `m` with the arm at the scenario's initial_q, base at the origin, mj_forward done.
DataPtr StartState(const mjModel* m, const Scene& scene, const Scenario& scenario);

// Nominal model options matching the plant: armature from the MJCF.
NominalModelOptions TwinOptions(const Scene& scene);

// The nominal model of the twin with those options: the plant's exact parameters.
NominalModel TwinModel(const Scene& scene);

}  // namespace mmbench::testing
