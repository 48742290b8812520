// Every point the operator's hand can map to is reachable by the arm with the gripper
// horizontal: the shipped operator mapping and the shipped robot agree (seed §2.8.1, Fig. 10).
#include <gtest/gtest.h>

#include "shared/config/config_loader.h"
#include "shared/hand/workspace_mapping.h"
#include "shared/kinematics/inverse_kinematics.h"

namespace handpick {
namespace {

TEST(MappingReachability, EveryMappedPointOfTheBoxIsReachableHorizontally) {
  const config::OperatorConfig station = config::LoadOperatorConfig(std::nullopt);
  const config::RobotConfig robot = config::LoadRobotConfig(std::nullopt);
  const hand::WorkspaceMapping mapping(station.hand().mapping());
  const kinematics::InverseKinematics ik(kinematics::ArmModel::FromConfig(robot.arm()));
  const config::InteractionBoxConfig& box = station.hand().mapping().box();
  // A 21 × 21 × 21 grid over the box and 10 % beyond each face (clamped to the edge there).
  constexpr int kSteps = 20;
  int points = 0;
  kinematics::JointVector current = kinematics::JointVector::Zero();
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      for (int k = 0; k <= kSteps; ++k) {
        const auto along = [](int step, double centre, double size) {
          return centre + size * 1.2 * (static_cast<double>(step) / kSteps - 0.5);
        };
        const Eigen::Vector3d palm(along(i, box.center_x_mm(), box.width_mm()),
                                   along(j, box.center_y_mm(), box.height_mm()),
                                   along(k, box.center_z_mm(), box.depth_mm()));
        const auto target = mapping.Map(palm);
        ASSERT_TRUE(target.has_value()) << palm.transpose();
        const kinematics::IkResult result =
            ik.Solve(kinematics::IkTarget{target->position_m, 0.0}, current);
        ASSERT_TRUE(result.ok()) << "palm " << palm.transpose() << " mm → "
                                 << target->position_m.transpose()
                                 << " m: " << kinematics::StatusMessage(result.status);
        EXPECT_LE(result.position_error_m(), 1e-9);
        current = result.joints_rad();
        ++points;
      }
    }
  }
  EXPECT_EQ(points, 21 * 21 * 21);
}

}  // namespace
}  // namespace handpick
