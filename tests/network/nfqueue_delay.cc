// handpick-netem-delay: the network fault tests' stand-in for netem's delay (this kernel has
// no sch_netem). It binds an NFQUEUE queue, holds every packet iptables sends there for a
// random mean ± jitter milliseconds and then accepts it. Bounded: it exits after --seconds or
// --max-packets, and on SIGTERM/SIGINT, releasing whatever it still holds.
#include <arpa/inet.h>
#include <libnetfilter_queue/libnetfilter_queue.h>
#include <linux/netfilter.h>
#include <poll.h>
#include <sched.h>
#include <sys/socket.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/network/held_packet_queue.h"

namespace {

using handpick::network_testing::DelaySpec;
using handpick::network_testing::HeldPacketQueue;

std::atomic<bool> g_stop{false};
void OnSignal(int) { g_stop.store(true); }

std::int64_t SteadyMicros() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct Options {
  std::uint16_t queue = 0;
  DelaySpec delay;
  double seconds = 60;
  std::uint64_t max_packets = 1'000'000;
  std::size_t capacity = 8192;
  bool realtime = false;  // SCHED_FIFO, so a loaded machine does not stall the held packets
};

// Counters of one run, printed as a JSON line at the end.
struct RunCounts {
  std::uint64_t received = 0;
  std::uint64_t passed_unheld = 0;  // the queue was full or the tool was stopping
  std::uint64_t receive_errors = 0;
  std::int64_t max_stall_us = 0;  // longest loop turn beyond its poll timeout (scheduling stall)
};

struct Session {
  nfq_handle* handle = nullptr;
  nfq_q_handle* queue = nullptr;
  HeldPacketQueue* held = nullptr;
  RunCounts counts;
  bool accepting_new = true;
};

void Accept(nfq_q_handle* queue, std::uint32_t id) {
  nfq_set_verdict(queue, id, NF_ACCEPT, 0, nullptr);
}

int OnPacket(nfq_q_handle* queue, nfgenmsg*, nfq_data* packet, void* data) {
  auto* session = static_cast<Session*>(data);
  const nfqnl_msg_packet_hdr* header = nfq_get_msg_packet_hdr(packet);
  if (header == nullptr) return 0;
  const std::uint32_t id = ntohl(header->packet_id);
  ++session->counts.received;
  if (!session->accepting_new || !session->held->Hold(id, SteadyMicros())) {
    ++session->counts.passed_unheld;
    Accept(queue, id);
  }
  return 0;
}

// Opens the netlink handle and binds queue `options.queue` (start-up; throws with what to do).
void Bind(const Options& options, Session* session) {
  session->handle = nfq_open();
  if (session->handle == nullptr) {
    throw std::runtime_error("nfq_open failed (needs root or CAP_NET_ADMIN, and nfnetlink_queue)");
  }
  session->queue = nfq_create_queue(session->handle, options.queue, &OnPacket, session);
  if (session->queue == nullptr) {
    throw std::runtime_error("cannot bind NFQUEUE " + std::to_string(options.queue) +
                             " (is another program bound to it in this network namespace?)");
  }
  if (nfq_set_mode(session->queue, NFQNL_COPY_META, 0) < 0 ||
      nfq_set_queue_maxlen(session->queue, static_cast<std::uint32_t>(options.capacity)) < 0) {
    throw std::runtime_error("cannot configure NFQUEUE " + std::to_string(options.queue));
  }
  nfnl_rcvbufsiz(nfq_nfnlh(session->handle), 8u << 20);
}

// Reads every netlink message waiting on `fd` without blocking.
void DrainSocket(int fd, Session* session, std::vector<char>* buffer) {
  while (true) {
    const ssize_t n = recv(fd, buffer->data(), buffer->size(), MSG_DONTWAIT);
    if (n > 0) {
      nfq_handle_packet(session->handle, buffer->data(), static_cast<int>(n));
      continue;
    }
    // ENOBUFS: the kernel dropped queue messages; the packets stay queued until their verdict.
    if (n < 0 && errno == ENOBUFS) {
      ++session->counts.receive_errors;
      continue;
    }
    return;
  }
}

// Milliseconds to wait for the next packet: until the next release, at most 20 ms so a stop
// request or the deadline is noticed quickly.
int PollTimeoutMs(const HeldPacketQueue& held, std::int64_t now_us) {
  std::int64_t wait_us = 20'000;
  if (const auto next = held.NextReleaseUs()) wait_us = std::min(wait_us, *next - now_us);
  return static_cast<int>(std::max<std::int64_t>(0, (wait_us + 999) / 1000));
}

void Run(const Options& options, Session* session) {
  const int fd = nfq_fd(session->handle);
  std::vector<char> buffer(1 << 16);
  std::vector<std::uint32_t> due;
  due.reserve(options.capacity);
  const std::int64_t end_us = SteadyMicros() + static_cast<std::int64_t>(options.seconds * 1e6);
  while (!g_stop.load() && session->counts.received < options.max_packets) {
    const std::int64_t now_us = SteadyMicros();
    if (now_us >= end_us) break;
    pollfd poll_fd{fd, POLLIN, 0};
    const int timeout_ms = PollTimeoutMs(*session->held, now_us);
    if (poll(&poll_fd, 1, timeout_ms) > 0) DrainSocket(fd, session, &buffer);
    const std::int64_t overrun_us = SteadyMicros() - now_us - timeout_ms * 1000;
    session->counts.max_stall_us = std::max(session->counts.max_stall_us, overrun_us);
    due.clear();
    session->held->PopDue(SteadyMicros(), &due);
    for (const std::uint32_t id : due) Accept(session->queue, id);
  }
  session->accepting_new = false;
  due.clear();
  session->held->PopAll(&due);
  const auto spacing = std::chrono::microseconds(
      due.empty() ? 0
                  : static_cast<std::int64_t>(options.delay.drain_ms * 1e3) /
                        static_cast<std::int64_t>(due.size()));
  for (const std::uint32_t id : due) {
    Accept(session->queue, id);
    if (spacing.count() > 0) std::this_thread::sleep_for(spacing);
  }
}

void PrintSummary(const Session& session) {
  std::printf(
      "{\"received\": %llu, \"held\": %llu, \"passed_unheld\": %llu, \"receive_errors\": %llu, "
      "\"mean_delay_ms\": %.3f, \"max_delay_ms\": %.3f, \"max_stall_ms\": %.3f}\n",
      static_cast<unsigned long long>(session.counts.received),
      static_cast<unsigned long long>(session.held->total_held()),
      static_cast<unsigned long long>(session.counts.passed_unheld),
      static_cast<unsigned long long>(session.counts.receive_errors), session.held->mean_delay_ms(),
      session.held->max_delay_ms(), static_cast<double>(session.counts.max_stall_us) / 1000.0);
  std::fflush(stdout);
}

void AddOptions(CLI::App& app, Options& options) {
  app.add_option("--queue", options.queue, "NFQUEUE number (iptables -j NFQUEUE --queue-num)")
      ->required();
  app.add_option("--delay-ms", options.delay.mean_ms, "Mean delay, milliseconds")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--jitter-ms", options.delay.jitter_ms, "Delays are uniform in mean ± this, ms")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--seed", options.delay.seed, "Random seed")->capture_default_str();
  app.add_option("--ramp-ms-per-s", options.delay.ramp_ms_per_s,
                 "The delay grows by this many ms per second from the first packet")
      ->check(CLI::Range(0.0, 999.0))
      ->capture_default_str();
  app.add_option("--drain-ms", options.delay.drain_ms,
                 "On stop, release what is still held spread over this many ms (0: at once)")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  app.add_option("--seconds", options.seconds, "Exit after this long (the tool never outlives it)")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  app.add_option("--max-packets", options.max_packets, "Exit after this many packets")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_flag("--realtime", options.realtime, "Run with SCHED_FIFO priority (needs root)");
}

// Real-time priority keeps the delay what it says on a loaded machine; without it the
// tool still works, so a refusal is only reported.
void RaisePriority() {
  sched_param param{};
  param.sched_priority = 20;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    std::fprintf(stderr, "handpick-netem-delay: SCHED_FIFO refused (%s); running unprioritized\n",
                 std::strerror(errno));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Delays the packets of an NFQUEUE queue by a random mean ± jitter (netem stand-in)",
               "handpick-netem-delay"};
  Options options;
  AddOptions(app, options);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGTERM, OnSignal);
  std::signal(SIGINT, OnSignal);
  if (options.realtime) RaisePriority();
  HeldPacketQueue held(options.delay, options.capacity);
  Session session;
  session.held = &held;
  try {
    Bind(options, &session);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "handpick-netem-delay: %s\n", e.what());
    if (session.handle != nullptr) nfq_close(session.handle);
    return 1;
  }
  std::printf("ready queue=%u\n", static_cast<unsigned>(options.queue));
  std::fflush(stdout);
  Run(options, &session);
  nfq_destroy_queue(session.queue);
  nfq_close(session.handle);
  PrintSummary(session);
  return 0;
}
