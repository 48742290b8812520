// Loading of handpick's protobuf text-format configuration files: built-in defaults, a user
// file merged over them, and validation of every field against the rules in its schema.
#pragma once

#include <google/protobuf/message.h>
#include <google/protobuf/text_format.h>

#include <filesystem>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "handpick/config/camera.pb.h"
#include "handpick/config/operator.pb.h"
#include "handpick/config/robot.pb.h"

namespace handpick::config {

// One problem found in a configuration: where it is, which field, and why it is refused.
struct ConfigIssue {
  std::string file;    // the file's path, or "<built-in defaults>"
  int line = 0;        // 1-based; 0 when the position is unknown
  int column = 0;      // 1-based; 0 when the position is unknown
  std::string field;   // dotted path such as "arm.elbow.min_deg"; empty for syntax errors
  std::string reason;  // what is wrong and what would be accepted

  // "FILE:LINE:COL: field: reason".
  std::string ToString() const;
};

// Thrown at start-up when a configuration cannot be used; what() lists every issue found.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigIssue> issues);
  const std::vector<ConfigIssue>& issues() const { return issues_; }

 private:
  std::vector<ConfigIssue> issues_;
};

// Parses `text` (called `file` in messages) into `out`, replacing its contents; unknown fields,
// repeated singular fields and syntax errors are issues. `locations` receives field positions.
std::vector<ConfigIssue> ParseText(std::string_view text, const std::string& file,
                                   google::protobuf::Message* out,
                                   google::protobuf::TextFormat::ParseInfoTree* locations);

// Checks every set field of `message` recursively: numbers finite and inside the schema's
// (min)/(max)/(greater_than) bounds, and every min_X ≤ max_X pair ordered. Issues point at
// `file` and, when `locations` knows the field, its line.
std::vector<ConfigIssue> Validate(const google::protobuf::Message& message, const std::string& file,
                                  const google::protobuf::TextFormat::ParseInfoTree* locations);

// Rules beyond the schema's bounds that a program knows (servo models, backends, unique ids):
// issues naming fields by dotted path ("servo_bus.waist.model", "a.b[2].c"); the loader fills
// in file, line and column.
using SemanticCheck = std::function<std::vector<ConfigIssue>(const google::protobuf::Message&)>;
using RobotConfigCheck = std::function<std::vector<ConfigIssue>(const RobotConfig&)>;

// Fills `out` with `defaults_text`, merges the file at `path` over it when given, and
// validates the result (schema bounds, then `check` when given). Throws ConfigError listing
// every issue (unreadable file included).
void LoadOver(std::string_view defaults_text, const std::optional<std::filesystem::path>& path,
              google::protobuf::Message* out, const SemanticCheck& check = {});

// Points each issue of `issues` at `file` and, when `locations` holds its field path, at the
// line and column where the field was written.
void LocateIssues(const google::protobuf::Message& root, const std::string& file,
                  const google::protobuf::TextFormat::ParseInfoTree* locations,
                  std::vector<ConfigIssue>* issues);

// The robot configuration: built-in defaults (the seed's arm, simulated) merged with `path`,
// then `check` (robot_server's hardware rules; see robot_server/hardware) when given.
RobotConfig LoadRobotConfig(const std::optional<std::filesystem::path>& path,
                            const RobotConfigCheck& check = {});

// The operator-station configuration: built-in defaults (scripted operator) merged with `path`.
OperatorConfig LoadOperatorConfig(const std::optional<std::filesystem::path>& path);

// The camera process's configuration: built-in defaults (a test pattern) merged with `path`;
// width and height must be even, a V4L2 source needs a /dev device.
CameraConfig LoadCameraConfig(const std::optional<std::filesystem::path>& path);

// The text format of `message`, every set field included: what --print-config shows.
std::string ToText(const google::protobuf::Message& message);

}  // namespace handpick::config
