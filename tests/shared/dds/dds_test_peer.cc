// The other process of the DDS integration tests: publishes one kind of traffic with the
// project's DDS layer, prints "ready" once it has, and runs until its stdin closes.
#include <poll.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "shared/dds/dds_flags.h"
#include "shared/dds/wall_clock.h"
#include "shared/dds/wire_version.h"
#include "shared/dds/writer.h"

namespace {

using namespace handpick;
using namespace std::chrono_literals;

struct PeerFlags {
  dds::DdsFlags dds;
  std::string mode;
  std::vector<std::string> robots;
  int count = 100;
  double rate_hz = 100;
  int stop_after_ms = -1;
};

void SayReady() {
  std::printf("ready\n");
  std::fflush(stdout);
}

// True once stdin is closed (the test's way of saying "exit"); waits at most `wait`.
bool StdinClosed(std::chrono::milliseconds wait) {
  pollfd p{STDIN_FILENO, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(wait.count())) <= 0) return false;
  char c;
  return read(STDIN_FILENO, &c, 1) <= 0;
}

void WaitForStdinClose() {
  const auto limit = std::chrono::steady_clock::now() + 120s;
  while (!StdinClosed(100ms) && std::chrono::steady_clock::now() < limit) {
  }
}

int Fail(const dds::Status& status) {
  std::fprintf(stderr, "dds_test_peer: %s\n", status.ToString().c_str());
  return 1;
}

int PublishCommands(const dds::Participant& participant, const PeerFlags& flags) {
  dds::Writer<handpick_OperatorCommand> writer(participant);
  if (auto s = writer.WaitForMatched(1, 30s); !s) return Fail(s);
  auto command = dds::MakeSample<handpick_OperatorCommand>(flags.robots.front());
  dds::SetText(command.station_id, "test-station");
  command.session_id = static_cast<std::uint64_t>(dds::WallClockMicros());
  for (int i = 1; i <= flags.count; ++i) {
    command.seq = static_cast<std::uint64_t>(i);
    command.kind = static_cast<handpick_CommandKind>(i % (handpick_CMD_REARM + 1));
    command.time_us = dds::WallClockMicros();
    dds::Status s = writer.Write(command);
    while (s.code() == DDS_RETCODE_TIMEOUT) s = writer.Write(command);  // queue full: retry
    if (!s) return Fail(s);
  }
  if (auto s = writer.WaitForAcks(30000ms); !s) return Fail(s);
  SayReady();
  return 0;
}

int PublishStatus(const dds::Participant& participant, const PeerFlags& flags) {
  dds::Writer<handpick_RobotStatus> writer(participant);
  auto status = dds::MakeSample<handpick_RobotStatus>(flags.robots.front());
  for (int i = 1; i <= flags.count; ++i) {
    status.seq = static_cast<std::uint64_t>(i);
    status.fruit_count = static_cast<std::uint32_t>(i);
    status.mode = handpick_MODE_PICKING_READY;
    status.time_us = dds::WallClockMicros();
    if (auto s = writer.Write(status); !s) return Fail(s);
  }
  SayReady();
  WaitForStdinClose();
  return 0;
}

int PublishTargets(const dds::Participant& participant, const PeerFlags& flags) {
  dds::Writer<handpick_TargetPose> writer(participant);
  const auto period = std::chrono::duration<double>(1.0 / flags.rate_hz);
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t seq = 0;
  bool ready = false;
  while (!StdinClosed(std::chrono::duration_cast<std::chrono::milliseconds>(period))) {
    const auto running = std::chrono::steady_clock::now() - start;
    if (flags.stop_after_ms >= 0 && running > std::chrono::milliseconds(flags.stop_after_ms)) {
      continue;  // the stream went quiet; the process (and its liveliness) stays
    }
    ++seq;
    for (const std::string& robot : flags.robots) {
      auto pose = dds::MakeSample<handpick_TargetPose>(robot);
      pose.seq = seq;
      pose.send_time_us = dds::WallClockMicros();
      pose.hand_present = true;
      if (auto s = writer.Write(pose); !s) return Fail(s);
    }
    if (!ready) SayReady();
    ready = true;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("handpick DDS test peer");
  PeerFlags flags;
  dds::AddDdsFlags(app, flags.dds);
  app.add_option("--mode", flags.mode, "commands | status | targets")
      ->required()
      ->check(CLI::IsMember({"commands", "status", "targets"}));
  app.add_option("--robots", flags.robots, "robot ids to publish for")->required();
  app.add_option("--count", flags.count, "commands or status updates to publish");
  app.add_option("--rate", flags.rate_hz, "target rate, Hz")->check(CLI::Range(1.0, 2000.0));
  app.add_option("--stop-after-ms", flags.stop_after_ms, "stop the target stream after this");
  CLI11_PARSE(app, argc, argv);
  try {
    const dds::Participant participant = dds::MakeParticipant(flags.dds);
    if (flags.mode == "commands") return PublishCommands(participant, flags);
    if (flags.mode == "status") return PublishStatus(participant, flags);
    return PublishTargets(participant, flags);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_test_peer: %s\n", e.what());
    return 1;
  }
}
