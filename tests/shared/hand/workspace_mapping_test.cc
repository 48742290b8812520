// Interaction box → sector-ring cylinder mapping (seed Eq. 28): corners, centre, clamping,
// inverse, NaN and configuration checks.
#include "shared/hand/workspace_mapping.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace handpick::hand {
namespace {

using ::testing::HasSubstr;
using Vec = Eigen::Vector3d;

double Deg(double rad) { return rad * 180 / std::numbers::pi; }

class WorkspaceMappingTest : public ::testing::Test {
 protected:
  config::MappingConfig config_;  // proto defaults: the seed's box and workspace
  WorkspaceMapping mapping_{config_};

  MappedTarget Map(const Vec& p) { return *mapping_.Map(p); }
};

TEST_F(WorkspaceMappingTest, EveryBoxCornerLandsOnTheWorkspaceBoundary) {
  for (const double x : {-117.5, 117.5}) {
    for (const double y : {200 - 73.5, 200 + 73.5}) {
      for (const double z : {-117.5, 117.5}) {
        const MappedTarget t = Map(Vec(x, y, z));
        const Vec& p = t.position_m;
        EXPECT_FALSE(t.clamped.any());
        EXPECT_NEAR(Deg(std::atan2(p.y(), p.x())), x < 0 ? 150 : 30, 1e-9);
        EXPECT_NEAR(std::hypot(p.x(), p.y()), z < 0 ? 0.44 : 0.24, 1e-12);  // far → 0.44
        EXPECT_NEAR(p.z(), y < 200 ? -0.09 : 0.27, 1e-12);
      }
    }
  }
}

TEST_F(WorkspaceMappingTest, CentreMapsToTheMiddleOfTheSectorRing) {
  const Vec p = Map(Vec(0, 200, 0)).position_m;
  EXPECT_NEAR(Deg(std::atan2(p.y(), p.x())), 90, 1e-9);
  EXPECT_NEAR(std::hypot(p.x(), p.y()), 0.34, 1e-12);
  EXPECT_NEAR(p.z(), 0.09, 1e-12);
  EXPECT_NEAR(p.x(), 0, 1e-12);
}

TEST_F(WorkspaceMappingTest, ClampsOutsideTheBoxAndFlagsEachAxis) {
  const MappedTarget only_x = Map(Vec(-300, 200, 0));
  EXPECT_TRUE(only_x.clamped.x);
  EXPECT_FALSE(only_x.clamped.y || only_x.clamped.z);
  EXPECT_TRUE(only_x.position_m.isApprox(Map(Vec(-117.5, 200, 0)).position_m));

  const MappedTarget all = Map(Vec(500, 10, 400));
  EXPECT_TRUE(all.clamped.x && all.clamped.y && all.clamped.z);
  EXPECT_TRUE(all.position_m.isApprox(Map(Vec(117.5, 126.5, 117.5)).position_m));
  EXPECT_FALSE(Map(Vec(117.5, 273.5, -117.5)).clamped.any());  // on the edge is inside
}

TEST_F(WorkspaceMappingTest, InverseRecoversTheBoxPoint) {
  for (const Vec& p : {Vec(0, 200, 0), Vec(-117.5, 126.5, 117.5), Vec(33.3, 250.1, -80.2),
                       Vec(117.5, 273.5, -117.5), Vec(-5, 130, 60)}) {
    const auto back = mapping_.Unmap(Map(p).position_m);
    ASSERT_TRUE(back.has_value());
    EXPECT_LT((back->position_mm - p).norm(), 1e-9) << p.transpose();
    EXPECT_FALSE(back->clamped.any());
  }
}

TEST_F(WorkspaceMappingTest, InverseClampsRobotPointsOutsideTheWorkspace) {
  const auto behind = mapping_.Unmap(Vec(0, -0.3, 0.5));  // behind the waist, above the top
  ASSERT_TRUE(behind.has_value());
  EXPECT_TRUE(behind->clamped.x && behind->clamped.y);
  EXPECT_FALSE(mapping_.Unmap(Vec(0, 0, 0.1)).has_value());  // on the axis: no angle
}

TEST_F(WorkspaceMappingTest, RefusesNonFinitePoints) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(mapping_.Map(Vec(nan, 200, 0)).has_value());
  EXPECT_FALSE(mapping_.Unmap(Vec(0.1, nan, 0)).has_value());
}

TEST(WorkspaceMappingSectorTest, WideSectorSweepsTheWayItsAnglesSayAndInverts) {
  config::MappingConfig config;
  config.mutable_workspace()->set_waist_left_deg(150);
  // right - left = -300°: clockwise from 150° through 90° and 0° to -150°.
  config.mutable_workspace()->set_waist_right_deg(-150);
  const WorkspaceMapping mapping(config);
  for (const double x : {-117.5, -50.0, 0.0, 60.0, 117.5}) {
    const Vec p(x, 180, 10);
    const auto target = mapping.Map(p);
    EXPECT_LT((mapping.Unmap(target->position_m)->position_mm - p).norm(), 1e-9) << x;
  }
  EXPECT_NEAR(Deg(std::atan2(mapping.Map(Vec(0, 200, 0))->position_m.y(),
                             mapping.Map(Vec(0, 200, 0))->position_m.x())),
              0, 1e-9);
}

TEST(ValidateMappingConfigTest, DefaultsAreValid) {
  EXPECT_TRUE(ValidateMappingConfig(config::MappingConfig(), "hand.mapping").empty());
}

TEST(ValidateMappingConfigTest, ReportsEveryBadFieldByName) {
  config::MappingConfig config;
  config.mutable_box()->set_width_mm(0);
  config.mutable_box()->set_depth_mm(std::numeric_limits<double>::quiet_NaN());
  config.mutable_workspace()->set_min_radius_m(0.5);
  config.mutable_workspace()->set_min_height_m(0.3);
  config.mutable_workspace()->set_waist_right_deg(150);
  const auto issues = ValidateMappingConfig(config, "hand.mapping");
  std::vector<std::string> fields;
  for (const auto& issue : issues) fields.push_back(issue.field);
  EXPECT_THAT(fields, ::testing::UnorderedElementsAre("hand.mapping.box.width_mm",
                                                      "hand.mapping.box.depth_mm",
                                                      "hand.mapping.workspace.min_radius_m",
                                                      "hand.mapping.workspace.min_height_m",
                                                      "hand.mapping.workspace.waist_right_deg"));
  try {
    WorkspaceMapping mapping(config);
    FAIL() << "an invalid mapping was built";
  } catch (const config::ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("hand.mapping.workspace.min_radius_m"));
  }
}

}  // namespace
}  // namespace handpick::hand
