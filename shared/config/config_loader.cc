#include "shared/config/config_loader.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/tokenizer.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <sstream>

#include "handpick/config/options.pb.h"

extern const char kRobotDefaultsText[];
extern const char kOperatorDefaultsText[];
extern const char kCameraDefaultsText[];

namespace handpick::config {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;
using google::protobuf::TextFormat;

constexpr char kDefaultsName[] = "<built-in defaults>";

// Collects the parser's complaints as issues of one file.
class IssueCollector : public google::protobuf::io::ErrorCollector {
 public:
  IssueCollector(const std::string& file, std::vector<ConfigIssue>* issues)
      : file_(file), issues_(issues) {}
  void AddError(int line, int column, const std::string& message) override {
    issues_->push_back({file_, line + 1, column + 1, "", message});
  }
  void AddWarning(int line, int column, const std::string& message) override {
    AddError(line, column, "warning treated as error: " + message);
  }

 private:
  const std::string& file_;
  std::vector<ConfigIssue>* issues_;
};

// Where a field stands in the validated file, and how to name it.
struct FieldContext {
  const std::string& file;
  const TextFormat::ParseInfoTree* locations;
  std::string path;
  std::vector<ConfigIssue>* issues;

  void Report(const FieldDescriptor* field, const std::string& reason) const {
    ConfigIssue issue{file, 0, 0, path + field->name(), reason};
    if (locations != nullptr) {
      const auto where = locations->GetLocation(field, field->is_repeated() ? 0 : -1);
      if (where.line >= 0) {
        issue.line = where.line + 1;
        issue.column = where.column + 1;
      }
    }
    issues->push_back(std::move(issue));
  }
};

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::optional<double> NumericValue(const Message& message, const FieldDescriptor* field) {
  const Reflection* r = message.GetReflection();
  switch (field->cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: return r->GetDouble(message, field);
    case FieldDescriptor::CPPTYPE_FLOAT: return r->GetFloat(message, field);
    case FieldDescriptor::CPPTYPE_INT32: return r->GetInt32(message, field);
    case FieldDescriptor::CPPTYPE_INT64: return static_cast<double>(r->GetInt64(message, field));
    case FieldDescriptor::CPPTYPE_UINT32: return r->GetUInt32(message, field);
    case FieldDescriptor::CPPTYPE_UINT64: return static_cast<double>(r->GetUInt64(message, field));
    default: return std::nullopt;
  }
}

void CheckBounds(const Message& message, const FieldDescriptor* field, const FieldContext& ctx) {
  const auto value = NumericValue(message, field);
  if (!value) return;
  const auto& options = field->options();
  const std::string unit_suffix = options.HasExtension(unit) ? " " + options.GetExtension(unit) : "";
  if (!std::isfinite(*value)) {
    ctx.Report(field, "value " + FormatNumber(*value) + " is not a finite number; give a number");
    return;
  }
  if (options.HasExtension(min) && *value < options.GetExtension(min)) {
    ctx.Report(field, "value " + FormatNumber(*value) + unit_suffix + " is below the minimum " +
                          FormatNumber(options.GetExtension(min)) + unit_suffix);
  }
  if (options.HasExtension(max) && *value > options.GetExtension(max)) {
    ctx.Report(field, "value " + FormatNumber(*value) + unit_suffix + " is above the maximum " +
                          FormatNumber(options.GetExtension(max)) + unit_suffix);
  }
  if (options.HasExtension(greater_than) && *value <= options.GetExtension(greater_than)) {
    ctx.Report(field, "value " + FormatNumber(*value) + unit_suffix + " must be greater than " +
                          FormatNumber(options.GetExtension(greater_than)) + unit_suffix);
  }
}

// For each set field named min_X (or X_min), the matching max_X must not be smaller.
void CheckOrderedPairs(const Message& message, const FieldContext& ctx) {
  const auto* descriptor = message.GetDescriptor();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const FieldDescriptor* low = descriptor->field(i);
    const std::string& name = low->name();
    std::string high_name;
    if (name.rfind("min_", 0) == 0) high_name = "max_" + name.substr(4);
    else if (name.size() > 4 && name.compare(name.size() - 4, 4, "_min") == 0)
      high_name = name.substr(0, name.size() - 4) + "_max";
    const FieldDescriptor* high = high_name.empty() ? nullptr : descriptor->FindFieldByName(high_name);
    if (high == nullptr || low->is_repeated() || high->is_repeated()) continue;
    const auto lo = NumericValue(message, low);
    const auto hi = NumericValue(message, high);
    if (lo && hi && *lo > *hi) {
      ctx.Report(low, "minimum " + FormatNumber(*lo) + " is greater than " + ctx.path + high_name +
                          " " + FormatNumber(*hi) + "; swap them or fix one");
    }
  }
}

// A string field against its (pattern).
void CheckPattern(const Message& message, const FieldDescriptor* field, const FieldContext& ctx) {
  const auto& options = field->options();
  if (field->cpp_type() != FieldDescriptor::CPPTYPE_STRING || !options.HasExtension(pattern))
    return;
  const std::string value = message.GetReflection()->GetString(message, field);
  if (std::regex_match(value, std::regex(options.GetExtension(pattern)))) return;
  ctx.Report(field, "value '" + value + "' is not " +
                        (options.HasExtension(pattern_hint) ? options.GetExtension(pattern_hint)
                                                            : options.GetExtension(pattern)));
}

// A set field's (needs): the sibling fields it cannot work without.
void CheckNeeds(const Message& message, const FieldDescriptor* field, const FieldContext& ctx) {
  if (!field->options().HasExtension(needs)) return;
  std::istringstream names(field->options().GetExtension(needs));
  for (std::string name; names >> name;) {
    const FieldDescriptor* sibling = message.GetDescriptor()->FindFieldByName(name);
    if (sibling != nullptr && !message.GetReflection()->HasField(message, sibling)) {
      ctx.Report(field, "needs " + ctx.path + name + " as well; set it or remove " + ctx.path +
                            field->name());
    }
  }
}

void ValidateMessage(const Message& message, const FieldContext& ctx) {
  const Reflection* r = message.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  r->ListFields(message, &fields);
  for (const FieldDescriptor* field : fields) {
    if (!field->is_repeated()) CheckNeeds(message, field, ctx);
    if (field->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE) {
      if (!field->is_repeated()) CheckBounds(message, field, ctx);
      if (!field->is_repeated()) CheckPattern(message, field, ctx);
      continue;
    }
    const int count = field->is_repeated() ? r->FieldSize(message, field) : 1;
    for (int i = 0; i < count; ++i) {
      const Message& child = field->is_repeated() ? r->GetRepeatedMessage(message, field, i)
                                                  : r->GetMessage(message, field);
      const auto* child_locations =
          ctx.locations ? ctx.locations->GetTreeForNested(field, field->is_repeated() ? i : -1)
                        : nullptr;
      std::string child_path = ctx.path + field->name();
      if (field->is_repeated()) child_path += "[" + std::to_string(i) + "]";
      ValidateMessage(child, {ctx.file, child_locations, child_path + ".", ctx.issues});
    }
  }
  CheckOrderedPairs(message, ctx);
}

// One step of a dotted field path: "name" or "name[index]" (index -1 for a singular field).
struct PathStep {
  std::string name;
  int index = -1;
};

std::vector<PathStep> SplitFieldPath(const std::string& path) {
  std::vector<PathStep> steps;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '.');) {
    PathStep step{part, -1};
    const std::size_t bracket = part.find('[');
    if (bracket != std::string::npos) {
      step.name = part.substr(0, bracket);
      step.index = std::atoi(part.c_str() + bracket + 1);
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

// Where `path` was written in the file, or nullopt when the file does not set it.
std::optional<TextFormat::ParseLocation> FindLocation(const google::protobuf::Descriptor* type,
                                                      const TextFormat::ParseInfoTree* tree,
                                                      const std::string& path) {
  const std::vector<PathStep> steps = SplitFieldPath(path);
  for (std::size_t i = 0; i < steps.size() && tree != nullptr && type != nullptr; ++i) {
    const FieldDescriptor* field = type->FindFieldByName(steps[i].name);
    if (field == nullptr) return std::nullopt;
    const int index = field->is_repeated() ? std::max(steps[i].index, 0) : -1;
    if (i + 1 == steps.size()) {
      const auto where = tree->GetLocation(field, index);
      if (where.line < 0) return std::nullopt;
      return where;
    }
    tree = tree->GetTreeForNested(field, index);
    type = field->message_type();
  }
  return std::nullopt;
}

std::string ReadFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ConfigError({{path.string(), 0, 0, "",
                        "cannot open the configuration file; check the path given to --config"}});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string ConfigIssue::ToString() const {
  std::string out = file;
  if (line > 0) out += ":" + std::to_string(line) + ":" + std::to_string(column);
  out += ": ";
  if (!field.empty()) out += field + ": ";
  return out + reason;
}

static std::string JoinIssues(const std::vector<ConfigIssue>& issues) {
  std::string text = "invalid configuration (" + std::to_string(issues.size()) + " problem" +
                     (issues.size() == 1 ? "" : "s") + "):";
  for (const auto& issue : issues) text += "\n  " + issue.ToString();
  return text;
}

ConfigError::ConfigError(std::vector<ConfigIssue> issues)
    : std::runtime_error(JoinIssues(issues)), issues_(std::move(issues)) {}

std::vector<ConfigIssue> ParseText(std::string_view text, const std::string& file, Message* out,
                                   TextFormat::ParseInfoTree* locations) {
  std::vector<ConfigIssue> issues;
  IssueCollector collector(file, &issues);
  TextFormat::Parser parser;
  parser.RecordErrorsTo(&collector);
  parser.WriteLocationsTo(locations);
  parser.AllowPartialMessage(false);
  if (!parser.ParseFromString(std::string(text), out) && issues.empty()) {
    issues.push_back({file, 0, 0, "", "could not be parsed as protobuf text format"});
  }
  return issues;
}

std::vector<ConfigIssue> Validate(const Message& message, const std::string& file,
                                  const TextFormat::ParseInfoTree* locations) {
  std::vector<ConfigIssue> issues;
  ValidateMessage(message, {file, locations, "", &issues});
  return issues;
}

namespace {

// Rules of the camera's configuration its bounds cannot state.
std::vector<ConfigIssue> CameraRules(const Message& message) {
  const auto& camera = static_cast<const CameraConfig&>(message);
  std::vector<ConfigIssue> violations;
  if (camera.width() % 2 != 0) {
    violations.push_back({.field = "width", .reason = std::to_string(camera.width()) +
                                       " is odd; 4:2:0 video needs an even width, e.g. 640"});
  }
  if (camera.height() % 2 != 0) {
    violations.push_back({.field = "height", .reason = std::to_string(camera.height()) +
                                        " is odd; 4:2:0 video needs an even height, e.g. 480"});
  }
  if (camera.source() == CAMERA_SOURCE_V4L2 && camera.device().rfind("/dev/", 0) != 0) {
    violations.push_back({.field = "device", .reason = "'" + camera.device() +
                                        "' is not a device node; give the camera's /dev/videoN "
                                        "(v4l2-ctl --list-devices lists them)"});
  }
  if (camera.min_bitrate_kbps() > camera.bitrate_kbps()) {
    violations.push_back(
        {.field = "min_bitrate_kbps",
         .reason = std::to_string(camera.min_bitrate_kbps()) + " is above bitrate_kbps (" +
                   std::to_string(camera.bitrate_kbps()) +
                   "); lower it, or set both equal to turn congestion control off"});
  }
  if (camera.source() == CAMERA_SOURCE_UNSPECIFIED) {
    violations.push_back({.field = "source", .reason = "choose CAMERA_SOURCE_TEST or CAMERA_SOURCE_V4L2"});
  }
  if (camera.format() == CAMERA_FORMAT_UNSPECIFIED) {
    violations.push_back({.field = "format", .reason = "choose CAMERA_FORMAT_YUY2, _MJPG, _I420 or _NV12"});
  }
  return violations;
}

}  // namespace

void LocateIssues(const Message& root, const std::string& file,
                  const TextFormat::ParseInfoTree* locations, std::vector<ConfigIssue>* issues) {
  for (ConfigIssue& issue : *issues) {
    issue.file = file;
    if (locations == nullptr || issue.field.empty()) continue;
    const auto where = FindLocation(root.GetDescriptor(), locations, issue.field);
    if (!where) continue;
    issue.line = where->line + 1;
    issue.column = where->column + 1;
  }
}

void LoadOver(std::string_view defaults_text, const std::optional<std::filesystem::path>& path,
              Message* out, const SemanticCheck& check) {
  auto issues = ParseText(defaults_text, kDefaultsName, out, nullptr);
  if (!issues.empty()) throw ConfigError(std::move(issues));
  TextFormat::ParseInfoTree locations;
  std::string file = kDefaultsName;
  if (path) {
    file = path->string();
    std::unique_ptr<Message> user(out->New());
    issues = ParseText(ReadFile(*path), file, user.get(), &locations);
    if (!issues.empty()) throw ConfigError(std::move(issues));
    out->MergeFrom(*user);
  }
  issues = Validate(*out, file, path ? &locations : nullptr);
  if (!issues.empty()) throw ConfigError(std::move(issues));
  if (!check) return;
  issues = check(*out);
  LocateIssues(*out, file, path ? &locations : nullptr, &issues);
  if (!issues.empty()) throw ConfigError(std::move(issues));
}

RobotConfig LoadRobotConfig(const std::optional<std::filesystem::path>& path,
                            const RobotConfigCheck& check) {
  RobotConfig config;
  SemanticCheck generic;
  if (check) {
    generic = [&check](const Message& message) {
      return check(static_cast<const RobotConfig&>(message));
    };
  }
  LoadOver(kRobotDefaultsText, path, &config, generic);
  return config;
}

OperatorConfig LoadOperatorConfig(const std::optional<std::filesystem::path>& path) {
  OperatorConfig config;
  LoadOver(kOperatorDefaultsText, path, &config);
  return config;
}

CameraConfig LoadCameraConfig(const std::optional<std::filesystem::path>& path) {
  CameraConfig config;
  LoadOver(kCameraDefaultsText, path, &config, CameraRules);
  return config;
}

std::string ToText(const Message& message) {
  std::string text;
  TextFormat::Printer printer;
  printer.SetUseShortRepeatedPrimitives(true);
  printer.PrintToString(message, &text);
  return text;
}

}  // namespace handpick::config
