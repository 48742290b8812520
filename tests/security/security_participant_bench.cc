// Cost of DDS Security at start-up: time to create (and delete) a participant on a fresh domain
// with the loopback profile, plain and as the robot identity, measured alternately in the same
// run. Prints the medians and their ratio.
//   security_participant_bench [--rounds N]
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "tests/support/dds_test_env.h"
#include "tests/security/security_test_env.h"

namespace {

using namespace handpick;

// Milliseconds to create and delete one participant with `flags`.
double CreateMs(const dds::DdsFlags& flags) {
  const auto start = std::chrono::steady_clock::now();
  { const dds::Participant participant = dds::MakeParticipant(flags); }
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
      .count();
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Secure vs plain DDS participant creation time", "security_participant_bench"};
  int rounds = 20;
  app.add_option("--rounds", rounds, "Participants created of each kind")
      ->check(CLI::Range(1, 1000));
  CLI11_PARSE(app, argc, argv);
  if (!security_testing::MissingTool("openssl").empty()) {
    std::printf("skipped: openssl is not installed\n");
    return 0;
  }
  const std::uint32_t domain = handpick::testing::TestDomain(0);
  const dds::DdsFlags plain = handpick::testing::LoopbackFlags(domain);
  // Another domain: one configuration per domain id per process.
  const dds::DdsFlags secure =
      security_testing::SecureFlags(domain + 1, security_testing::Material().ours, "robot");
  std::vector<double> plain_ms;
  std::vector<double> secure_ms;
  for (int i = 0; i < rounds; ++i) {
    plain_ms.push_back(CreateMs(plain));
    secure_ms.push_back(CreateMs(secure));
  }
  const double plain_median = Median(plain_ms);
  const double secure_median = Median(secure_ms);
  std::printf(
      "{\"rounds\": %d, \"plain_ms_median\": %.2f, \"secure_ms_median\": %.2f, "
      "\"secure_over_plain\": %.1f}\n",
      rounds, plain_median, secure_median, secure_median / plain_median);
  return 0;
}
