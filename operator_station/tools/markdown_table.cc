#include "operator_station/tools/markdown_table.h"

#include <fmt/format.h>

namespace handpick::tools {
namespace {

std::string Line(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& cell : cells) line += " " + cell + " |";
  return line + "\n";
}

}  // namespace

void MarkdownTable::AddRow(std::vector<std::string> cells) {
  cells.resize(headers_.size());
  rows_.push_back(std::move(cells));
}

std::string MarkdownTable::ToString() const {
  std::string text = Line(headers_);
  text += Line(std::vector<std::string>(headers_.size(), "---"));
  for (const auto& row : rows_) text += Line(row);
  return text;
}

std::string FormatNumber(std::optional<double> value, int decimals) {
  if (!value) return "–";
  std::string text = fmt::format("{:.{}f}", *value, decimals);
  // A value that rounds to zero prints without a sign ("-0.0" reads as a measured lead).
  if (text.front() == '-' && text.find_first_not_of("-0.") == std::string::npos) text.erase(0, 1);
  return text;
}

}  // namespace handpick::tools
