// A markdown table built row by row, for the evaluation's report.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace handpick::tools {

class MarkdownTable {
 public:
  explicit MarkdownTable(std::vector<std::string> headers) : headers_(std::move(headers)) {}

  // Adds a row; missing cells are left empty, extra cells are dropped.
  void AddRow(std::vector<std::string> cells);
  std::string ToString() const;

 private:
  std::vector<std::string> headers_;
  std::vector<std::vector<std::string>> rows_;
};

// `value` with `decimals` digits after the point, or "–" when empty.
std::string FormatNumber(std::optional<double> value, int decimals);

}  // namespace handpick::tools
