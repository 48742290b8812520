// Exactly-once, in-order admission of commands and gestures. DDS reliability delivers each
// sample once per reader, but a restarted station, a second station or a replayed recording
// can still bring duplicates or old samples; the gate decides by (station, session, seq).
// Pure: no clock, no I/O, no allocation after construction.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "shared/dds/session_history.h"
#include "shared/dds/text_field.h"

namespace handpick::dds {

enum class GateVerdict {
  kAccepted,          // next in order: apply it
  kAcceptedAfterGap,  // newer than expected: apply it; `missed` earlier ones never arrived
  kDuplicate,         // this seq was already admitted: ignore
  kStale,             // older than the last admitted seq of this session: ignore
  kOldSession,        // from a session the station's current one replaced: ignore
};

struct GateDecision {
  GateVerdict verdict = GateVerdict::kAccepted;
  std::uint64_t missed = 0;  // with kAcceptedAfterGap: how many seqs were skipped

  bool accepted() const {
    return verdict == GateVerdict::kAccepted || verdict == GateVerdict::kAcceptedAfterGap;
  }
};

// A station's sequence numbers start at 1 in each session; a session id is random per station
// start, and a session not seen before replaces the station's current one (SessionHistory).
class SequenceGate {
 public:
  // Remembers up to `max_stations` stations; beyond that the least recently admitted one is
  // forgotten (its next sample then starts fresh).
  explicit SequenceGate(std::size_t max_stations = 8);

  GateDecision Admit(std::string_view station_id, std::uint64_t session_id, std::uint64_t seq);

  // For OperatorCommand and GestureEvent samples.
  template <class Sample>
  GateDecision Admit(const Sample& sample) {
    return Admit(TextOf(sample.station_id), sample.session_id, sample.seq);
  }

  // Forgets every station (e.g. after a robot server restart of its intake).
  void Clear();

 private:
  static constexpr std::size_t kStationIdMax = 32;
  struct Station {
    std::array<char, kStationIdMax> id{};
    std::size_t id_length = 0;
    SessionHistory sessions;
    std::uint64_t last_seq = 0;
    std::uint64_t last_used = 0;  // admission counter, for least-recently-used eviction
    bool in_use = false;
  };

  Station* Find(std::string_view station_id);
  Station& Claim(std::string_view station_id);
  static GateDecision Next(Station& station, std::uint64_t seq);

  std::vector<Station> stations_;
  std::uint64_t admissions_ = 0;
};

// "accepted", "duplicate", ... for logs.
const char* GateVerdictName(GateVerdict verdict);

}  // namespace handpick::dds
