#include "operator_station/monitor/status_command.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>

#include "operator_station/monitor/believed_samples.h"
#include "operator_station/monitor/monitor_qos.h"
#include "operator_station/monitor/status_board.h"
#include "operator_station/monitor/stop_signal.h"
#include "shared/app/program.h"
#include "shared/dds/link_clock.h"
#include "shared/dds/reader.h"
#include "shared/dds/text_field.h"
#include "shared/dds/wait_set.h"
#include "shared/logging/logging.h"

namespace handpick::monitor {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

constexpr dds::WaitToken kSampleArrived = 1;
constexpr auto kStatusWaitSlice = 100ms;
constexpr auto kRedrawPeriod = 200ms;  // ~5 Hz
// --once without --robot-id: after the first status, how long more robots may still appear.
constexpr auto kDiscoverySettle = 500ms;
constexpr std::string_view kClearScreen = "\x1b[H\x1b[2J";

// Owns the status and joint-state readers and the board of what they delivered.
class StatusFeed {
 public:
  StatusFeed(const dds::Participant& participant, const std::string& robot_id)
      : believed_(robot_id),
        reader_(participant, {.robot_id = robot_id,
                              .max_samples_per_take = 64,
                              .qos = MonitorReaderQos(dds::Role::kStatus)}),
        // The newest joint state per robot (KEEP_LAST 1, best effort), taken at each wake-up
        // for the status: the 50 Hz stream never wakes the monitor by itself.
        joints_reader_(participant, {.robot_id = robot_id, .max_samples_per_take = 64}),
        waitset_(participant) {
    waitset_.AttachData(reader_.handle(), kSampleArrived);
  }

  // Waits up to `timeout` and folds what arrived into the board; calls `on_change(robot_id)`
  // for each robot whose line changed. False on a DDS failure (logged).
  template <class OnChange>
  bool Poll(std::chrono::milliseconds timeout, OnChange&& on_change) {
    const auto woke = waitset_.Wait(timeout);
    const auto taken = reader_.Take();
    if (!woke.ok() || !taken.ok()) {
      logging::Get("monitor")->error(
          "{}", woke.ok() ? taken.status().ToString() : woke.status().ToString());
      return false;
    }
    const std::int64_t received_us = dds::MonotonicMicros();
    for (const handpick_RobotStatus& status : taken->samples) {
      if (!believed_.Believe(status)) continue;
      if (board_.Update(status, received_us)) on_change(std::string(dds::TextOf(status.robot_id)));
    }
    const dds::Status joints =
        believed_.TakeBelieved(joints_reader_, [&](const handpick_JointState& joint_state) {
          if (board_.UpdateJoints(joint_state)) {
            on_change(std::string(dds::TextOf(joint_state.robot_id)));
          }
        });
    believed_.Report();
    if (!joints.ok()) logging::Get("monitor")->error("{}", joints.ToString());
    return joints.ok();
  }

  // Status writers currently matched (one per robot server).
  std::uint32_t MatchedWriters() const {
    const auto matched = reader_.Matched();
    return matched.ok() ? matched->current_count : 0;
  }
  const RobotStatusBoard& board() const { return board_; }

 private:
  BelievedSamples believed_;
  dds::Reader<handpick_RobotStatus> reader_;
  dds::Reader<handpick_JointState> joints_reader_;
  dds::WaitSet waitset_;
  RobotStatusBoard board_;
};

// --once is complete: the requested robot reported, or (no filter) at least one robot and as
// many as there are status writers, after a short settle for late discoveries; and each robot
// shown sent its joints' feedback (until the deadline: then its servo columns show "-").
bool OnceComplete(const StatusFeed& feed, const StatusOptions& options,
                  Clock::time_point first_seen) {
  if (!feed.board().AllHaveJoints()) return false;
  if (!options.robot_id.empty()) return feed.board().Has(options.robot_id);
  if (feed.board().empty()) return false;
  return feed.board().size() >= feed.MatchedWriters() &&
         Clock::now() - first_seen >= kDiscoverySettle;
}

int ReportNothingSeen(const StatusFeed& feed, const StatusOptions& options, std::uint32_t domain) {
  const auto log = logging::Get("monitor");
  if (options.robot_id.empty()) {
    log->error("no robot on domain {}; is robot_server running with the same --domain?", domain);
  } else {
    log->error(
        "robot '{}' sent no status on domain {} within {:.1f} s (robots seen: {}); check "
        "its --robot-id and --domain",
        options.robot_id, domain, options.timeout_s,
        feed.board().empty() ? "none"
                             : fmt::format("{}", fmt::join(feed.board().RobotIds(), ", ")));
  }
  return app::kExitFailure;
}

int RunOnce(StatusFeed& feed, const StatusOptions& options, std::uint32_t domain,
            std::ostream& out) {
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(options.timeout_s));
  Clock::time_point first_seen{};
  while (!OnceComplete(feed, options, first_seen) && Clock::now() < deadline && !StopRequested()) {
    if (!feed.Poll(kStatusWaitSlice, [&](const std::string&) {
          if (first_seen == Clock::time_point{}) first_seen = Clock::now();
        })) {
      return app::kExitFailure;
    }
  }
  const bool seen =
      options.robot_id.empty() ? !feed.board().empty() : feed.board().Has(options.robot_id);
  if (!seen) return ReportNothingSeen(feed, options, domain);
  const std::int64_t now_us = dds::MonotonicMicros();
  out << (options.json ? feed.board().RenderJson(now_us) : feed.board().Render(now_us))
      << std::flush;
  return app::kExitOk;
}

// A terminal: the whole table redrawn ~5 Hz (ages keep moving).
int RunRedraw(StatusFeed& feed, std::uint32_t domain, std::ostream& out) {
  auto next_draw = Clock::now();
  while (!StopRequested()) {
    if (!feed.Poll(kStatusWaitSlice, [](const std::string&) {})) return app::kExitFailure;
    if (Clock::now() < next_draw) continue;
    next_draw += kRedrawPeriod;
    out << kClearScreen;
    if (feed.board().empty())
      out << fmt::format("waiting for robots on domain {} ...\n", domain);
    else
      out << feed.board().Render(dds::MonotonicMicros());
    out << "\nCtrl-C to quit\n" << std::flush;
  }
  return app::kExitOk;
}

// A pipe or file (or --json): the header once, then one line whenever a robot's shown state
// changes; with --json no header and the robot's JSON object as its line.
int RunLines(StatusFeed& feed, bool json, std::ostream& out) {
  bool header_printed = json;
  while (!StopRequested()) {
    const bool ok = feed.Poll(kStatusWaitSlice, [&](const std::string& robot_id) {
      if (!header_printed) out << StatusHeader() << "\n";
      header_printed = true;
      const std::int64_t now_us = dds::MonotonicMicros();
      out << (json ? feed.board().JsonOf(robot_id, now_us) : feed.board().LineOf(robot_id, now_us))
          << "\n"
          << std::flush;
    });
    if (!ok) return app::kExitFailure;
  }
  return app::kExitOk;
}

}  // namespace

int RunStatus(const dds::Participant& participant, const StatusOptions& options,
              std::ostream& out) {
  StatusFeed feed(participant, options.robot_id);
  if (options.once) return RunOnce(feed, options, participant.domain_id(), out);
  if (options.redraw && !options.json) return RunRedraw(feed, participant.domain_id(), out);
  return RunLines(feed, options.json, out);
}

}  // namespace handpick::monitor
