#include "tests/network/joint_state_json.h"

namespace handpick::network_testing {
namespace {

using nlohmann::json;

handpick_ServoState ServoFromJson(const json& servo) {
  handpick_ServoState out{};
  out.position_rad = servo.value("position_rad", 0.0);
  out.velocity_rad_s = servo.value("velocity_rad_s", 0.0);
  out.goal_rad = servo.value("goal_rad", 0.0);
  out.load_fraction = servo.value("load_fraction", 0.0);
  out.stale = servo.value("stale", false);
  return out;
}

bool JointStateFromJson(const json& sample, handpick_JointState* out) {
  const auto joints = sample.find("joints");
  if (joints == sample.end() || !joints->is_array() || joints->size() != 4) return false;
  *out = {};
  out->seq = sample.value("seq", std::uint64_t{0});
  out->time_us = sample.value("time_us", std::int64_t{0});
  for (std::size_t j = 0; j < 4; ++j) out->joints[j] = ServoFromJson((*joints)[j]);
  out->cutter_on = sample.value("cutter_on", false);
  out->applied_target_seq = sample.value("applied_target_seq", std::uint64_t{0});
  out->applied_target_capture_time_us =
      sample.value("applied_target_capture_time_us", std::int64_t{0});
  out->goal_write_time_us = sample.value("goal_write_time_us", std::int64_t{0});
  out->mono_us = sample.value("mono_us", std::int64_t{0});
  out->applied_target_capture_mono_us =
      sample.value("applied_target_capture_mono_us", std::int64_t{0});
  out->goal_write_mono_us = sample.value("goal_write_mono_us", std::int64_t{0});
  out->applied_target_latency_us = sample.value("applied_target_latency_us", std::int64_t{-1});
  out->latency_uncertainty_us = sample.value("latency_uncertainty_us", std::int64_t{0});
  return true;
}

}  // namespace

std::vector<handpick_JointState> JointStatesFromJson(const std::vector<json>& samples,
                                                     std::int64_t from_us, std::int64_t to_us) {
  std::vector<handpick_JointState> states;
  for (const json& sample : samples) {
    handpick_JointState state;
    if (!JointStateFromJson(sample, &state)) continue;
    if (state.time_us >= from_us && state.time_us < to_us) states.push_back(state);
  }
  return states;
}

}  // namespace handpick::network_testing
