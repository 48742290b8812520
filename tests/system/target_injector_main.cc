// system_target_injector: sends malformed targets to a robot in picking-ready + tracking and
// prints, one line each, "KIND rejected_total=N" with the robot's count after it; then
// "valid" after streaming a valid target, and "done". Exit 1 if the robot never got ready.
//   system_target_injector --robot-id ID --domain N --dds-profile FILE
#include <CLI/CLI.hpp>
#include <cstdio>

#include "tests/system/target_injector.h"

int main(int argc, char** argv) {
  using namespace handpick;
  using namespace std::chrono_literals;
  CLI::App app{"Sends malformed targets to a robot (system test helper)", "system_target_injector"};
  dds::DdsFlags flags;
  double heartbeat_hz = 50;
  int settle_ms = 400;
  dds::AddDdsFlags(app, flags);
  app.add_option("--heartbeat-hz", heartbeat_hz, "Rate of the hand-less keep-alive targets");
  app.add_option("--settle-ms", settle_ms, "Wait after each bad target before reading the status");
  CLI11_PARSE(app, argc, argv);
  try {
    system_testing::TargetInjector injector(flags, heartbeat_hz);
    if (!injector.BringToTracking(60s)) return 1;
    std::printf("tracking\n");
    std::fflush(stdout);
    for (const system_testing::BadTarget kind : system_testing::kBadTargets) {
      const std::uint64_t rejected = injector.SendBad(kind, std::chrono::milliseconds(settle_ms));
      std::printf("%s rejected_total=%llu\n", system_testing::BadTargetName(kind),
                  static_cast<unsigned long long>(rejected));
      std::fflush(stdout);
    }
    injector.StreamValid(2s);
    std::printf("valid\n");
    std::fflush(stdout);
    injector.StreamValid(500ms);  // keep the link up while the test reads the motion
    std::printf("done\n");
    std::fflush(stdout);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "system_target_injector: %s\n", e.what());
    return 1;
  }
}
