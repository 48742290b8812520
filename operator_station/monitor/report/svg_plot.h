// A small SVG chart: two linear axes (numbers, local clock times or named categories), bars,
// marks and lines in data coordinates, a title and a legend. Enough for the harvest report's
// figures, drawn on the server so the page needs no script and opens offline.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace handpick::report {

struct AxisSpec {
  double min = 0;
  double max = 1;
  std::string label;
  bool clock = false;                   // values are µs since the epoch, shown as local HH:MM
  std::vector<std::string> categories;  // category i spans [i, i + 1); replaces number ticks
};

// Text for HTML and SVG content and attributes.
std::string Escape(std::string_view text);

class SvgPlot {
 public:
  SvgPlot(std::string title, AxisSpec x, AxisSpec y, int width = 560, int height = 300);

  void Rect(double x0, double x1, double y0, double y1, const char* colour,
            const std::string& tip = {});
  // A dot, or a cross (told apart without colour).
  void Mark(double x, double y, const char* colour, bool cross);
  void Line(const std::vector<double>& xs, const std::vector<double>& ys, const char* colour);
  void Legend(const std::vector<std::pair<std::string, const char*>>& entries);
  std::string Svg() const;

 private:
  double X(double value) const;
  double Y(double value) const;
  std::string Axes() const;
  std::string Ticks(const AxisSpec& axis, bool horizontal) const;

  std::string title_;
  AxisSpec x_;
  AxisSpec y_;
  int width_;
  int height_;
  std::string body_;
  std::string legend_;
};

}  // namespace handpick::report
