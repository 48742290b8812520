// Closed-form IK with the four-step selection versus KDL's numerical ChainIkSolverPos_LMA on
// the same chain (built from the same D-H config) and the same random reachable targets.
//
// LMA gets the full FK frame of the ground-truth joints as its goal (position + the
// orientation the 4-DOF arm can reach, which fixes the approach pitch like our target does),
// weights L = (1, 1, 1, 0.1, 0.1, 0.1) (1 rad of orientation counts as 0.1 m), eps = 1e-10,
// at most 500 iterations, from one fixed neutral seed (waist 90°, shoulder 45°, elbow −90°,
// wrist 45°: the picking-ready posture). Success = error ≤ 1e-9 m; "admissible" also needs
// the configured joint limits (our solver only ever returns admissible solutions).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <map>
#include <string>

#include "shared/kinematics/inverse_kinematics.h"
#include "tests/shared/kinematics/reachable_targets.h"

namespace handpick::kinematics {
namespace {

constexpr int kTargetCount = 2000;
constexpr double kSuccessM = 1e-9;

KDL::Chain ChainFromModel(const ArmModel& arm) {
  KDL::Chain chain;
  for (int i = 0; i < kJointCount; ++i) {
    const JointModel& j = arm.joint(i);
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(j.a_m, j.alpha_rad, j.d_m, 0.0)));
  }
  return chain;
}

KDL::Frame ToKdl(const Eigen::Isometry3d& frame) {
  const Eigen::Matrix3d& r = frame.linear();
  return KDL::Frame(
      KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1),
                    r(2, 2)),
      KDL::Vector(frame.translation().x(), frame.translation().y(), frame.translation().z()));
}

// Everything both solvers share, built once.
struct Problem {
  ArmModel arm = testing::DefaultArm();
  InverseKinematics ik{arm};
  std::vector<testing::ReachableSample> samples =
      testing::SampleReachableTargets(arm, kTargetCount, 2024);
  std::vector<KDL::Frame> goals;
  KDL::Chain chain = ChainFromModel(arm);
  JointVector neutral{DegToRad(90), DegToRad(45), DegToRad(-90), DegToRad(45)};

  Problem() {
    for (const auto& sample : samples) goals.push_back(ToKdl(arm.ForwardFrame(sample.joints_rad)));
  }
  Eigen::Matrix<double, 6, 1> LmaWeights() const {
    return (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 0.1, 0.1, 0.1).finished();
  }
};

const Problem& TheProblem() {
  static const Problem problem;
  return problem;
}

// Accuracy over the whole target set, measured once outside the timed loops.
struct Accuracy {
  double success_rate = 0;
  double admissible_rate = 0;
  double max_error_m = 0;  // over successful solves
};

Accuracy ClosedFormAccuracy(const Problem& p) {
  Accuracy a;
  for (const auto& sample : p.samples) {
    const IkResult result = p.ik.Solve(sample.target, p.neutral);
    if (!result.ok()) continue;
    const double error =
        (p.arm.ForwardPosition(result.joints_rad()) - sample.target.position_m).norm();
    a.max_error_m = std::max(a.max_error_m, error);
    a.success_rate += error <= kSuccessM;
    a.admissible_rate += error <= kSuccessM && p.arm.WithinJointLimits(result.joints_rad());
  }
  a.success_rate /= p.samples.size();
  a.admissible_rate /= p.samples.size();
  return a;
}

Accuracy LmaAccuracy(const Problem& p) {
  KDL::ChainIkSolverPos_LMA lma(p.chain, p.LmaWeights(), 1e-10, 500, 1e-15);
  KDL::JntArray seed(kJointCount), out(kJointCount);
  for (int i = 0; i < kJointCount; ++i) seed(i) = p.neutral[i];
  Accuracy a;
  double worst = 0;
  for (std::size_t k = 0; k < p.samples.size(); ++k) {
    const int code = lma.CartToJnt(seed, p.goals[k], out);
    JointVector q;
    for (int i = 0; i < kJointCount; ++i) q[i] = out(i);
    const double error = (p.arm.ForwardPosition(q) - p.samples[k].target.position_m).norm();
    const bool hit = code >= 0 && error <= kSuccessM;
    if (hit) worst = std::max(worst, error);
    a.success_rate += hit;
    a.admissible_rate += hit && p.arm.WithinJointLimits(q);
  }
  a.max_error_m = worst;
  a.success_rate /= p.samples.size();
  a.admissible_rate /= p.samples.size();
  return a;
}

void Report(benchmark::State& state, const Accuracy& a) {
  state.counters["success_rate"] = a.success_rate;
  state.counters["admissible_rate"] = a.admissible_rate;
  state.counters["max_error_m"] = a.max_error_m;
}

void BM_ClosedFormSolveAndSelect(benchmark::State& state) {
  const Problem& p = TheProblem();
  std::size_t k = 0;
  for (auto _ : state) {
    IkResult result = p.ik.Solve(p.samples[k].target, p.neutral);
    benchmark::DoNotOptimize(result);
    k = (k + 1 == p.samples.size()) ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations());
  Report(state, ClosedFormAccuracy(p));
}
BENCHMARK(BM_ClosedFormSolveAndSelect);

void BM_KdlLma(benchmark::State& state) {
  const Problem& p = TheProblem();
  KDL::ChainIkSolverPos_LMA lma(p.chain, p.LmaWeights(), 1e-10, 500, 1e-15);
  KDL::JntArray seed(kJointCount), out(kJointCount);
  for (int i = 0; i < kJointCount; ++i) seed(i) = p.neutral[i];
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(lma.CartToJnt(seed, p.goals[k], out));
    k = (k + 1 == p.samples.size()) ? 0 : k + 1;
  }
  state.SetItemsProcessed(state.iterations());
  Report(state, LmaAccuracy(p));
}
BENCHMARK(BM_KdlLma);

// Console output plus the CPU time per target of each benchmark, for the ratio summary.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type == Run::RT_Iteration)
        ns_per_target_[run.run_name.function_name] =
            run.GetAdjustedCPUTime() * benchmark::GetTimeUnitMultiplier(benchmark::kNanosecond) /
            benchmark::GetTimeUnitMultiplier(run.time_unit);
    }
    ConsoleReporter::ReportRuns(runs);
  }
  void PrintRatio() const {
    const auto closed = ns_per_target_.find("BM_ClosedFormSolveAndSelect");
    const auto lma = ns_per_target_.find("BM_KdlLma");
    if (closed == ns_per_target_.end() || lma == ns_per_target_.end()) return;
    std::printf("\nper target: closed form %.1f ns, KDL LMA %.1f ns, LMA / closed form = %.1fx\n",
                closed->second, lma->second, lma->second / closed->second);
  }

 private:
  std::map<std::string, double> ns_per_target_;
};

}  // namespace
}  // namespace handpick::kinematics

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  handpick::kinematics::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  reporter.PrintRatio();
  benchmark::Shutdown();
  return 0;
}
