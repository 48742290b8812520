// `handpick-monitor record FILE.mcap`: every handpick topic of the domain, plus the arm's link
// transforms ("/<robot>/tf") and fault log ("/<robot>/log"), into an MCAP file until Ctrl-C,
// SIGTERM or --duration; progress on stderr every few seconds.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <string>

#include "shared/dds/participant.h"
#include "shared/dds/qos.h"
#include "shared/kinematics/arm_model.h"
#include "shared/mcap/mcap_writer.h"

namespace handpick::recording {

struct RecordOptions {
  std::string path;
  mcap::McapWriterOptions writer{};
  double duration_s = 0;                               // 0 = until stopped
  std::string robot_id{};                              // "" = every robot
  std::chrono::milliseconds chunk_flush_period{1000};  // most a SIGKILL loses
  std::chrono::milliseconds progress_period{3000};
  std::function<dds::Qos(dds::Role)> reader_qos{};  // empty = dds::QosFor
};

// Records until `stop_requested()` or the duration; returns an app exit code.
int RunRecord(const dds::Participant& participant, const RecordOptions& options,
              const kinematics::ArmModel& arm, const std::function<bool()>& stop_requested);

}  // namespace handpick::recording
