#include "shared/dds/sequence_gate.h"

#include <algorithm>
#include <cstring>

namespace handpick::dds {

SequenceGate::SequenceGate(std::size_t max_stations)
    : stations_(std::max<std::size_t>(max_stations, 1)) {}

void SequenceGate::Clear() {
  std::fill(stations_.begin(), stations_.end(), Station{});
  admissions_ = 0;
}

SequenceGate::Station* SequenceGate::Find(std::string_view station_id) {
  station_id = station_id.substr(0, kStationIdMax);
  for (Station& s : stations_) {
    if (s.in_use && std::string_view(s.id.data(), s.id_length) == station_id) return &s;
  }
  return nullptr;
}

SequenceGate::Station& SequenceGate::Claim(std::string_view station_id) {
  auto oldest =
      std::min_element(stations_.begin(), stations_.end(), [](const Station& a, const Station& b) {
        if (a.in_use != b.in_use) return !a.in_use;
        return a.last_used < b.last_used;
      });
  *oldest = Station{};
  oldest->in_use = true;
  oldest->id_length = std::min(station_id.size(), kStationIdMax);
  std::memcpy(oldest->id.data(), station_id.data(), oldest->id_length);
  return *oldest;
}

GateDecision SequenceGate::Next(Station& station, std::uint64_t seq) {
  if (seq == station.last_seq) return {GateVerdict::kDuplicate, 0};
  if (seq < station.last_seq) return {GateVerdict::kStale, 0};
  const std::uint64_t missed = seq - station.last_seq - 1;
  station.last_seq = seq;
  return {missed == 0 ? GateVerdict::kAccepted : GateVerdict::kAcceptedAfterGap, missed};
}

GateDecision SequenceGate::Admit(std::string_view station_id, std::uint64_t session_id,
                                 std::uint64_t seq) {
  Station* station = Find(station_id);
  if (station == nullptr) station = &Claim(station_id);
  switch (station->sessions.Classify(session_id)) {
    case SessionHistory::Kind::kReplaced:
      return {GateVerdict::kOldSession, 0};
    case SessionHistory::Kind::kNew:
      station->sessions.Start(session_id);
      station->last_seq = 0;
      break;
    case SessionHistory::Kind::kCurrent:
      break;
  }
  station->last_used = ++admissions_;
  return Next(*station, seq);
}

const char* GateVerdictName(GateVerdict verdict) {
  switch (verdict) {
    case GateVerdict::kAccepted:
      return "accepted";
    case GateVerdict::kAcceptedAfterGap:
      return "accepted after a gap";
    case GateVerdict::kDuplicate:
      return "duplicate";
    case GateVerdict::kStale:
      return "stale";
    case GateVerdict::kOldSession:
      return "old session";
  }
  return "unknown";
}

}  // namespace handpick::dds
