#include "robot_server/tools/kinematics/kinematics_report.h"

#include <fmt/format.h>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace handpick::tools {
namespace {

using kinematics::IkCandidate;
using kinematics::IkResult;
using kinematics::IkStatus;
using kinematics::JointVector;

nlohmann::json DegreesJson(const JointVector& joints_rad) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < kinematics::kJointCount; ++i) {
    const double value = joints_rad[i];
    out.push_back(std::isfinite(value) ? nlohmann::json(kinematics::RadToDeg(value))
                                       : nlohmann::json(nullptr));
  }
  return out;
}

std::string DegreesText(const JointVector& joints_rad) {
  if (!joints_rad.allFinite()) return "(no solution on this branch)";
  return fmt::format("waist {:8.3f}°  shoulder {:8.3f}°  elbow {:8.3f}°  wrist_pitch {:8.3f}°",
                     kinematics::RadToDeg(joints_rad[0]), kinematics::RadToDeg(joints_rad[1]),
                     kinematics::RadToDeg(joints_rad[2]), kinematics::RadToDeg(joints_rad[3]));
}

const char* BranchName(const IkCandidate& candidate) {
  const bool front = candidate.facing == kinematics::Facing::kFront;
  const bool negative = candidate.elbow == kinematics::Elbow::kNegative;
  if (front) return negative ? "front, elbow θ3 ≤ 0" : "front, elbow θ3 ≥ 0";
  return negative ? "back (θ1 ± 180°), elbow θ3 ≤ 0" : "back (θ1 ± 180°), elbow θ3 ≥ 0";
}

// Why a candidate was refused, or that it was admissible / selected.
std::string Verdict(const IkResult& result, int index) {
  const IkCandidate& candidate = result.candidates[index];
  if (index == result.selected) return "selected (least weighted motion)";
  if (candidate.verdict == IkStatus::kOk) {
    return fmt::format("admissible, motion cost {:.4g} rad²", candidate.motion_cost);
  }
  if (candidate.verdict == IkStatus::kJointLimit) {
    return fmt::format("rejected: {} outside its limits",
                       kinematics::JointName(candidate.violated_joint));
  }
  if (candidate.verdict == IkStatus::kIncorrect) {
    return fmt::format("rejected: FK misses the target by {:.3g} m", candidate.position_error_m);
  }
  return std::string("rejected: ") + kinematics::StatusToken(candidate.verdict);
}

nlohmann::json CandidatesJson(const IkResult& result) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < result.candidate_count; ++i) {
    const IkCandidate& candidate = result.candidates[i];
    out.push_back({{"branch", BranchName(candidate)},
                   {"verdict", kinematics::StatusToken(candidate.verdict)},
                   {"selected", i == result.selected},
                   {"detail", Verdict(result, i)},
                   {"joints_deg", DegreesJson(candidate.joints_rad)}});
  }
  return out;
}

}  // namespace

nlohmann::json ForwardJson(const JointVector& joints_rad, const kinematics::ArmPose& pose) {
  return {{"position_m", {pose.position_m.x(), pose.position_m.y(), pose.position_m.z()}},
          {"pitch_deg", kinematics::RadToDeg(pose.approach_pitch_rad)},
          {"joints_deg", DegreesJson(joints_rad)}};
}

std::string ForwardText(const JointVector& joints_rad, const kinematics::ArmPose& pose) {
  return fmt::format("joints   {}\nposition x {:.6f} m  y {:.6f} m  z {:.6f} m\npitch    {:.3f}°\n",
                     DegreesText(joints_rad), pose.position_m.x(), pose.position_m.y(),
                     pose.position_m.z(), kinematics::RadToDeg(pose.approach_pitch_rad));
}

nlohmann::json InverseJson(const IkResult& result, bool with_candidates) {
  nlohmann::json out;
  if (result.ok()) {
    out = {{"reachable", true},
           {"joints_deg", DegreesJson(result.joints_rad())},
           {"error_m", result.position_error_m()}};
  } else {
    out = {{"reachable", false},
           {"reason", kinematics::StatusToken(result.status)},
           {"message", kinematics::StatusMessage(result.status)}};
  }
  if (with_candidates) out["candidates"] = CandidatesJson(result);
  return out;
}

std::string InverseText(const IkResult& result, bool with_candidates) {
  std::string out =
      result.ok() ? fmt::format("reachable\njoints   {}\nerror    {:.3g} m\n",
                                DegreesText(result.joints_rad()), result.position_error_m())
                  : fmt::format("unreachable ({}): {}\n", kinematics::StatusToken(result.status),
                                kinematics::StatusMessage(result.status));
  if (!with_candidates) return out;
  for (int i = 0; i < result.candidate_count; ++i) {
    out += fmt::format("candidate {} [{}]: {}\n    {}\n", i + 1, BranchName(result.candidates[i]),
                       Verdict(result, i), DegreesText(result.candidates[i].joints_rad));
  }
  return out;
}

JointVector ParseJointListDeg(const std::string& text, const std::string& flag) {
  JointVector joints;
  std::istringstream stream(text);
  std::string item;
  int count = 0;
  while (std::getline(stream, item, ',')) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value) ||
        count >= kinematics::kJointCount) {
      throw std::invalid_argument(fmt::format(
          "{} '{}': expected four finite angles in degrees separated by commas, e.g. 90,45,-90,45",
          flag, text));
    }
    joints[count++] = kinematics::DegToRad(value);
  }
  if (count != kinematics::kJointCount) {
    throw std::invalid_argument(
        fmt::format("{} '{}': expected 4 angles (waist,shoulder,elbow,wrist_pitch), got {}", flag,
                    text, count));
  }
  return joints;
}

}  // namespace handpick::tools
