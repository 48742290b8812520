// Control-table data and unit conversions of AX-12A, MX-28 (1.0) and MX-28 (2.0).
#include "robot_server/hardware/dynamixel/control_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace handpick::hardware::dynamixel {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRpm = 2 * kPi / 60;

TEST(ControlTable, ModelsHaveTheirDocumentedNumbersAndAddresses) {
  const ServoModel& ax = *FindModel("ax12a");
  const ServoModel& mx1 = *FindModel("mx28-p1");
  const ServoModel& mx2 = *FindModel("mx28-p2");
  EXPECT_EQ(ax.model_number, 12);
  EXPECT_EQ(mx1.model_number, 29);
  EXPECT_EQ(mx2.model_number, 30);
  EXPECT_EQ(ax.Get(Item::kGoalPosition).address, 30);
  EXPECT_EQ(mx1.Get(Item::kPresentPosition).address, 36);
  EXPECT_EQ(mx2.Get(Item::kGoalPosition).address, 116);
  EXPECT_EQ(mx2.Get(Item::kGoalPosition).size, 4);
  EXPECT_EQ(mx2.Get(Item::kPresentPosition).address, 132);
  EXPECT_EQ(mx2.Get(Item::kHardwareErrorStatus).address, 70);
  EXPECT_EQ(mx2.Get(Item::kTorqueEnable).address, 64);
  EXPECT_EQ(ax.Find(Item::kHardwareErrorStatus), nullptr);
  EXPECT_EQ(FindModelByNumber(Protocol::kV2, 30), &mx2);
  EXPECT_EQ(FindModelByNumber(Protocol::kV1, 30), nullptr);
  EXPECT_EQ(FindModel("mx64"), nullptr);
  EXPECT_EQ(mx1.FindByName("moving_speed"), &mx1.Get(Item::kMovingSpeed));
}

TEST(ControlTable, ItemsNeverOverlapWithinAModel) {
  for (const ServoModel* model : AllModels()) {
    for (const ControlItem& a : model->items) {
      for (const ControlItem& b : model->items) {
        if (&a == &b) continue;
        EXPECT_FALSE(a.address < b.address + b.size && b.address < a.address + a.size)
            << model->name << ": " << a.name << " overlaps " << b.name;
      }
    }
  }
}

TEST(ControlTable, PositionConversions) {
  const ServoModel& ax = *FindModel("ax12a");
  const ServoModel& mx = *FindModel("mx28-p1");
  const ControlItem& ax_goal = ax.Get(Item::kGoalPosition);
  EXPECT_NEAR(RawToUnits(ax, ax_goal, 1024), 300.0 * kPi / 180, 1e-12);  // 1024 ticks = 300°
  EXPECT_NEAR(RawToUnits(mx, mx.Get(Item::kGoalPosition), 2048), kPi, 1e-12);
  EXPECT_EQ(UnitsToRaw(mx, mx.Get(Item::kGoalPosition), kPi), 2048u);
  EXPECT_FALSE(UnitsToRaw(ax, ax_goal, -0.1));  // below tick 0
  EXPECT_FALSE(UnitsToRaw(ax, ax_goal, std::nan("")));
}

TEST(ControlTable, SpeedUnitsPerModel) {
  const ServoModel& ax = *FindModel("ax12a");
  const ServoModel& mx1 = *FindModel("mx28-p1");
  const ServoModel& mx2 = *FindModel("mx28-p2");
  EXPECT_NEAR(SpeedRawToRadPerSecond(ax, 300), 300 * 0.111 * kRpm, 1e-12);
  EXPECT_NEAR(SpeedRawToRadPerSecond(ax, 1024 + 300), -300 * 0.111 * kRpm, 1e-12);  // CW
  EXPECT_NEAR(SpeedRawToRadPerSecond(mx1, 100), 100 * 0.114 * kRpm, 1e-12);
  EXPECT_NEAR(SpeedRawToRadPerSecond(mx2, static_cast<std::uint32_t>(-100)), -100 * 0.229 * kRpm,
              1e-12);
  EXPECT_EQ(RadPerSecondToSpeedRaw(mx2, 100 * 0.229 * kRpm), 100u);
  EXPECT_EQ(RadPerSecondToSpeedRaw(ax, 0), 0u);     // 0 = maximum speed
  EXPECT_EQ(RadPerSecondToSpeedRaw(ax, 1e-6), 1u);  // slowest controlled speed, not "max"
  EXPECT_EQ(RadPerSecondToSpeedRaw(ax, 1e6), 1023u);
}

TEST(ControlTable, LoadVoltageTemperatureAndReturnDelay) {
  const ServoModel& ax = *FindModel("ax12a");
  const ServoModel& mx2 = *FindModel("mx28-p2");
  EXPECT_NEAR(LoadRawToFraction(ax, 500), 0.5, 1e-12);           // CCW, 0.1 % per unit
  EXPECT_NEAR(LoadRawToFraction(ax, 1024 + 250), -0.25, 1e-12);  // CW
  EXPECT_NEAR(LoadRawToFraction(mx2, static_cast<std::uint16_t>(-300)), -0.3, 1e-12);
  EXPECT_EQ(LoadRawToFraction(ax, FractionToLoadRaw(ax, -0.4)), -0.4);
  EXPECT_NEAR(RawToUnits(ax, ax.Get(Item::kPresentVoltage), 121), 12.1, 1e-12);
  EXPECT_EQ(RawToUnits(ax, ax.Get(Item::kPresentTemperature), 45), 45);
  EXPECT_EQ(RawToUnits(ax, ax.Get(Item::kReturnDelayTime), 250), 500);  // 2 µs per unit
  EXPECT_EQ(UnitsToRaw(ax, ax.Get(Item::kReturnDelayTime), 20), 10u);
}

TEST(ControlTable, BaudCodes) {
  EXPECT_EQ(BaudCodeToBps(Protocol::kV1, 1), 1000000u);
  EXPECT_EQ(BaudCodeToBps(Protocol::kV1, 34), 57142u);
  EXPECT_EQ(BaudCodeToBps(Protocol::kV1, 252), 3000000u);
  EXPECT_EQ(BaudCodeToBps(Protocol::kV2, 3), 1000000u);
  EXPECT_EQ(BaudCodeToBps(Protocol::kV2, 7), 4500000u);
  EXPECT_FALSE(BaudCodeToBps(Protocol::kV2, 8));
  EXPECT_EQ(BpsToBaudCode(Protocol::kV1, 57600), 34u);
  EXPECT_EQ(BpsToBaudCode(Protocol::kV2, 57600), 1u);
  EXPECT_FALSE(BpsToBaudCode(Protocol::kV2, 4200000));
}

}  // namespace
}  // namespace handpick::hardware::dynamixel
