#include "operator_station/console/session_tally.h"

#include <variant>

#include "shared/harvest_log/harvest_figures.h"

namespace handpick::console {

void SessionTally::Put(const harvest_log::LogRow& row) {
  const auto* pick = std::get_if<harvest_log::PickRow>(&row);
  if (pick == nullptr) return;
  if (!picks_.empty() && picks_.back().session_id != pick->session_id) picks_.clear();
  if (picks_.size() >= kMaxPicks) picks_.erase(picks_.begin());
  picks_.push_back(*pick);
  changed_ = true;
}

const nlohmann::json& SessionTally::Json() {
  if (!changed_) return json_;
  const harvest_log::HarvestFigures f = harvest_log::ComputeFigures(picks_, {}, {});
  const auto mean = [](const harvest_log::Summary& s) {
    return s.count > 0 ? nlohmann::json(s.mean) : nlohmann::json(nullptr);
  };
  json_ = {{"session_id", picks_.empty() ? 0 : picks_.back().session_id},
           {"picked", f.completed},
           {"failed", f.failed},
           {"success_rate", f.picks > 0 ? nlohmann::json(f.success_rate) : nlohmann::json(nullptr)},
           {"operator_mean_s", mean(f.operator_s)},
           {"automatic_mean_s", mean(f.automatic_s)}};
  changed_ = false;
  return json_;
}

}  // namespace handpick::console
