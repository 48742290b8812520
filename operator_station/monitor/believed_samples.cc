#include "operator_station/monitor/believed_samples.h"

#include "shared/logging/logging.h"

namespace handpick::monitor {

BelievedSamples::BelievedSamples(const std::string& robot_id)
    : from_(robot_id.empty() ? "a robot on the domain" : "robot '" + robot_id + "'") {}

void BelievedSamples::Report() {
  if (const std::uint64_t dropped = refused_.TakeReport(dds::MonotonicMicros())) {
    logging::Get("monitor")->error("{}",
                                   wire::RefusedReportText(dropped, from_, refused_.latest()));
  }
}

}  // namespace handpick::monitor
