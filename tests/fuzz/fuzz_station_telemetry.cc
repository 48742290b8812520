// Fuzz target: raw CDR bytes as any handpick sample a monitor or the station receives
// (JointState, RobotStatus, HarvestEvent, Fault, and the operator topics the monitor echoes),
// converted to JSON and to one JSON line as handpick-monitor prints them, and to its readable
// text. Invariant: whatever a peer sent, the line is valid JSON that parses back to an object
// holding the sample's robot id.
#include <nlohmann/json.hpp>
#include <string>

#include "handpick_operator.h"
#include "handpick_robot.h"
#include "operator_station/monitor/human_text.h"
#include "shared/dds/text_field.h"
#include "shared/wire/sample_json.h"
#include "tests/fuzz/cdr_sample.h"
#include "tests/fuzz/fuzz_check.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

using handpick::fuzz::FuzzInput;

template <typename Sample>
void Convert(FuzzInput& input, const dds_topic_descriptor_t& type) {
  const auto encoding = handpick::fuzz::TakeCdrEncoding(input);
  Sample sample;
  if (!DecodeCdr(input.TakeRest(), encoding, type, &sample)) return;
  const nlohmann::json fields = handpick::wire::ToJson(sample);
  const std::string line = handpick::wire::ToJsonLine(fields);
  HANDPICK_FUZZ_CHECK(line.find('\n') == std::string::npos, "one line per sample");
  const auto parsed = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
  HANDPICK_FUZZ_CHECK(parsed.is_object(), "the line is a JSON object");
  HANDPICK_FUZZ_CHECK(parsed.contains("robot_id") && parsed["robot_id"].is_string(),
                      "the line names the robot");
  HANDPICK_FUZZ_CHECK(!handpick::monitor::FormatHuman(type.m_typename, parsed).empty(),
                      "readable text for every sample");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput input({data, size});
  switch (input.TakeIndex(8)) {
    case 0:
      Convert<handpick_JointState>(input, handpick_JointState_desc);
      break;
    case 1:
      Convert<handpick_RobotStatus>(input, handpick_RobotStatus_desc);
      break;
    case 2:
      Convert<handpick_HarvestEvent>(input, handpick_HarvestEvent_desc);
      break;
    case 3:
      Convert<handpick_Fault>(input, handpick_Fault_desc);
      break;
    case 4:
      Convert<handpick_TargetPose>(input, handpick_TargetPose_desc);
      break;
    case 5:
      Convert<handpick_GestureEvent>(input, handpick_GestureEvent_desc);
      break;
    case 6:
      Convert<handpick_OperatorCommand>(input, handpick_OperatorCommand_desc);
      break;
    default:
      Convert<handpick_HandFrameSample>(input, handpick_HandFrameSample_desc);
      break;
  }
  return 0;
}
