// The session's running figures for the console's tiles (fruits picked, success rate, mean
// time per fruit split into operator targeting and automatic pick), computed exactly as the
// harvest report computes them: the robot's samples go through the harvest log's row builder
// and the report's figures, kept in memory for the newest station session.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "shared/harvest_log/harvest_log_builder.h"

namespace handpick::console {

class SessionTally : private harvest_log::RowSink {
 public:
  SessionTally() = default;
  SessionTally(const SessionTally&) = delete;
  SessionTally& operator=(const SessionTally&) = delete;

  template <class Sample>
  void Add(const Sample& sample) {
    builder_.Add(sample);
  }
  // {"session_id", "picked", "failed", "success_rate", "operator_mean_s", "automatic_mean_s"};
  // the means are null until there is a fruit to time.
  const nlohmann::json& Json();

 private:
  void Put(const harvest_log::LogRow& row) override;

  // How many picks of one session it keeps (a long day is ~2,000).
  static constexpr std::size_t kMaxPicks = 20'000;

  harvest_log::HarvestLogBuilder builder_{*this};
  std::vector<harvest_log::PickRow> picks_;  // of the newest session
  bool changed_ = true;
  nlohmann::json json_;
};

}  // namespace handpick::console
