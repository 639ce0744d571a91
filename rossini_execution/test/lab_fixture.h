/// @file lab_fixture.h
/// Test fixture: the lab cell of rossini_description with its UR10e-class arm and a collision checker.
#pragma once

#include "rossini_execution/collision_checker.h"
#include "rossini_execution/execution_controller.h"

#include <rossini_core/ssm.h>

#include <string>

namespace rossini_execution_test {

inline const std::string kDescriptionDir = ROSSINI_DESCRIPTION_DIR;

struct Lab {
  rossini_core::CellDescription cell = rossini_core::loadCell(kDescriptionDir + "/cells/lab.yaml", kDescriptionDir);
  const rossini_core::RobotInstance& arm = cell.robot("arm");
  rossini_core::RobotModel model = rossini_core::loadRobotModel(kDescriptionDir, arm.model);
  rossini_execution::CollisionChecker checker{model.chain(), arm.base_pose.isometry(), cell.static_geometry, 0.01};

  /// Controller options with the arm's joint limits, control period `period` [s] and Table 4.3's SSM values.
  rossini_execution::ExecutionControllerOptions controllerOptions(double period) const {
    rossini_execution::ExecutionControllerOptions o;
    o.limits.qd_max = checker.chain().velocityLimits();
    o.limits.qd_min = -o.limits.qd_max;
    o.limits.qdd_max = model.accelerationLimits();
    o.limits.qdd_min = -o.limits.qdd_max;
    o.limits.T_r = period;
    o.ssm = rossini_core::ssmPreset("table4_3");
    return o;
  }
};

}  // namespace rossini_execution_test
