// Per-frame cost of the hand pipeline (filter chain + mapping + gestures) on a synthetic
// stream with taps and frame-rate changes, against baselines measured in the same run: the
// mapping alone and a plain copy of the frame. Median of repetitions:
//   hand_pipeline_bench --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "shared/hand/hand_pipeline.h"
#include "tests/shared/hand/synthetic_hand.h"

namespace handpick::hand {
namespace {

constexpr std::size_t kStreamFrames = 4096;

const std::vector<HandFrame>& Stream() {
  static const std::vector<HandFrame> frames = [] {
    std::vector<HandFrame> out;
    std::int64_t t_us = 0;
    for (std::size_t i = 0; i < kStreamFrames; ++i) {
      t_us += (i % 64 < 32) ? 8'700 : 27'000;  // 115 fps, then 37 fps
      const double s = static_cast<double>(i) * 0.01;
      const double dip = (i % 60 < 6) ? 15.0 * std::sin(static_cast<double>(i % 60) * 0.5) : 0.0;
      out.push_back(testing::FrameAt(
          t_us,
          testing::PalmDownHand(Eigen::Vector3d(90 * std::sin(s), 200 + 60 * std::cos(1.3 * s),
                                                80 * std::sin(0.7 * s)),
                                dip),
          static_cast<std::int64_t>(i)));
    }
    return out;
  }();
  return frames;
}

// Each pass over the stream continues the clock, so timestamps keep increasing.
HandFrame Shifted(const HandFrame& frame, std::int64_t pass, std::int64_t stream_span_us) {
  HandFrame shifted = frame;
  shifted.timestamp_us += pass * stream_span_us;
  return shifted;
}

void RunPipeline(benchmark::State& state, const char* order) {
  config::HandPipelineConfig config;
  config.mutable_filters()->set_order(order);
  HandPipeline pipeline(config);
  HandPipelineOutput out;
  const auto& frames = Stream();
  const std::int64_t span_us = frames.back().timestamp_us + 10'000;
  std::vector<HandFrame> passes{frames.begin(), frames.end()};
  std::size_t i = 0;
  std::int64_t pass = 0;
  for (auto _ : state) {
    pipeline.Process(passes[i], &out);
    benchmark::DoNotOptimize(out);
    if (++i == passes.size()) {
      state.PauseTiming();
      i = 0;
      ++pass;
      for (std::size_t k = 0; k < frames.size(); ++k) passes[k] = Shifted(frames[k], pass, span_us);
      state.ResumeTiming();
    }
  }
  benchmark::DoNotOptimize(out.counters.hand_frames);
}

void BM_PipelineDefaultChain(benchmark::State& state) { RunPipeline(state, "one_euro,deadband"); }
void BM_PipelineAllFilters(benchmark::State& state) {
  RunPipeline(state, "lwlr,one_euro,deadband");
}

void BM_BaselineMappingOnly(benchmark::State& state) {
  const WorkspaceMapping mapping{config::MappingConfig()};
  const auto& frames = Stream();
  std::size_t i = 0;
  for (auto _ : state) {
    auto target = mapping.Map(frames[i].hand->palm_position_mm);
    benchmark::DoNotOptimize(target);
    i = (i + 1) % frames.size();
  }
}

void BM_BaselineFrameCopy(benchmark::State& state) {
  const auto& frames = Stream();
  std::size_t i = 0;
  HandFrame copy;
  for (auto _ : state) {
    copy = frames[i];
    benchmark::DoNotOptimize(copy);
    i = (i + 1) % frames.size();
  }
}

BENCHMARK(BM_PipelineDefaultChain);
BENCHMARK(BM_PipelineAllFilters);
BENCHMARK(BM_BaselineMappingOnly);
BENCHMARK(BM_BaselineFrameCopy);

}  // namespace
}  // namespace handpick::hand

BENCHMARK_MAIN();
