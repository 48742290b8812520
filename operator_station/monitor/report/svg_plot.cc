#include "operator_station/monitor/report/svg_plot.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "operator_station/monitor/report/local_time.h"
#include "shared/stats/sample_stats.h"
#include "shared/web/markup_escape.h"

namespace handpick::report {
namespace {

// Plot area margins, pixels: room for tick labels left and below, the title above.
constexpr double kLeft = 56;
constexpr double kRight = 12;
constexpr double kTop = 28;
constexpr double kBottom = 42;
constexpr double kTickTarget = 6;  // about this many ticks per axis

double ClockStep(double span_us) {
  constexpr double kMinuteUs = 60e6;
  for (double minutes : {1.0, 5.0, 15.0, 30.0, 60.0, 120.0, 180.0, 360.0, 720.0}) {
    if (span_us / (minutes * kMinuteUs) <= kTickTarget + 2) return minutes * kMinuteUs;
  }
  return 1440 * kMinuteUs;
}

std::string ClockLabel(double us) { return LocalTimeText(static_cast<std::int64_t>(us), "%H:%M"); }

std::string NumberLabel(double value) {
  if (std::abs(value) < 1e-12) return "0";
  return fmt::format("{:g}", value);
}

}  // namespace

std::string Escape(std::string_view text) { return web::MarkupEscaped(text); }

SvgPlot::SvgPlot(std::string title, AxisSpec x, AxisSpec y, int width, int height)
    : title_(std::move(title)), x_(std::move(x)), y_(std::move(y)), width_(width), height_(height) {
  if (!(x_.max > x_.min)) x_.max = x_.min + 1;
  if (!(y_.max > y_.min)) y_.max = y_.min + 1;
}

double SvgPlot::X(double value) const {
  return kLeft + (value - x_.min) / (x_.max - x_.min) * (width_ - kLeft - kRight);
}

double SvgPlot::Y(double value) const {
  return height_ - kBottom - (value - y_.min) / (y_.max - y_.min) * (height_ - kTop - kBottom);
}

void SvgPlot::Rect(double x0, double x1, double y0, double y1, const char* colour,
                   const std::string& tip) {
  const double left = X(std::min(x0, x1));
  const double top = Y(std::max(y0, y1));
  body_ +=
      fmt::format(R"svg(<rect x="{:.1f}" y="{:.1f}" width="{:.1f}" height="{:.1f}" fill="{}">)svg",
                  left, top, std::abs(X(x1) - X(x0)), std::abs(Y(y0) - Y(y1)), colour);
  if (!tip.empty()) body_ += "<title>" + Escape(tip) + "</title>";
  body_ += "</rect>";
}

void SvgPlot::Mark(double x, double y, const char* colour, bool cross) {
  const double px = X(x);
  const double py = Y(y);
  if (cross) {
    body_ += fmt::format(
        R"svg(<path d="M{:.1f} {:.1f}l6 6m0 -6l-6 6" stroke="{}" stroke-width="1.5"/>)svg", px - 3,
        py - 3, colour);
  } else {
    body_ += fmt::format(
        R"svg(<circle cx="{:.1f}" cy="{:.1f}" r="2.5" fill="{}" fill-opacity="0.6"/>)svg", px, py,
        colour);
  }
}

void SvgPlot::Line(const std::vector<double>& xs, const std::vector<double>& ys,
                   const char* colour) {
  if (xs.empty()) return;
  std::string points;
  for (std::size_t i = 0; i < xs.size() && i < ys.size(); ++i) {
    points += fmt::format("{:.1f},{:.1f} ", X(xs[i]), Y(ys[i]));
  }
  body_ +=
      fmt::format(R"svg(<polyline points="{}" fill="none" stroke="{}" stroke-width="1.2"/>)svg",
                  points, colour);
}

// Top right, beside the title; ~6.5 px per character of the 11 px font.
void SvgPlot::Legend(const std::vector<std::pair<std::string, const char*>>& entries) {
  const auto entry_width = [](const std::string& name) {
    return 24 + 6.5 * static_cast<double>(name.size());
  };
  double total = 0;
  for (const auto& entry : entries) total += entry_width(entry.first);
  double x = std::max(width_ * 0.3, width_ - kRight - total);
  for (const auto& [name, colour] : entries) {
    legend_ += fmt::format(
        R"svg(<rect x="{:.0f}" y="8" width="10" height="10" fill="{}"/><text x="{:.0f}" y="17" class="legend">{}</text>)svg",
        x, colour, x + 14, Escape(name));
    x += entry_width(name);
  }
}

std::string SvgPlot::Ticks(const AxisSpec& axis, bool horizontal) const {
  std::string out;
  const auto tick = [&](double value, const std::string& label) {
    if (horizontal) {
      const double px = X(value);
      out += fmt::format(
          R"svg(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}" class="grid"/><text x="{0:.1f}" y="{3:.1f}" text-anchor="middle">{4}</text>)svg",
          px, Y(y_.min), Y(y_.max), Y(y_.min) + 14, Escape(label));
    } else {
      const double py = Y(value);
      out += fmt::format(
          R"svg(<line x1="{0:.1f}" y1="{1:.1f}" x2="{2:.1f}" y2="{1:.1f}" class="grid"/><text x="{3:.1f}" y="{4:.1f}" text-anchor="end">{5}</text>)svg",
          X(x_.min), py, X(x_.max), X(x_.min) - 4, py + 4, Escape(label));
    }
  };
  if (!axis.categories.empty()) {
    for (std::size_t i = 0; i < axis.categories.size(); ++i) {
      tick(static_cast<double>(i) + 0.5, axis.categories[i]);
    }
    return out;
  }
  const double step = axis.clock ? ClockStep(axis.max - axis.min)
                                 : stats::NiceStep((axis.max - axis.min) / kTickTarget);
  for (double v = std::ceil(axis.min / step) * step; v <= axis.max + step * 1e-9; v += step) {
    tick(v, axis.clock ? ClockLabel(v) : NumberLabel(v));
  }
  return out;
}

std::string SvgPlot::Axes() const {
  return fmt::format(
      R"svg(<text x="{:.0f}" y="18" class="title">{}</text>)svg"
      R"svg(<text x="{:.0f}" y="{}" text-anchor="middle" class="label">{}</text>)svg"
      R"svg(<text x="12" y="{:.0f}" text-anchor="middle" class="label" transform="rotate(-90 12 {:.0f})">{}</text>)svg",
      kLeft, Escape(title_), (X(x_.min) + X(x_.max)) / 2, height_ - 8, Escape(x_.label),
      (Y(y_.min) + Y(y_.max)) / 2, (Y(y_.min) + Y(y_.max)) / 2, Escape(y_.label));
}

std::string SvgPlot::Svg() const {
  return fmt::format(
      R"svg(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {0} {1}" width="{0}" height="{1}" role="img" aria-label="{2}">{3}{4}{5}{6}</svg>)svg",
      width_, height_, Escape(title_), Axes(), Ticks(x_, true), Ticks(y_, false), body_ + legend_);
}

}  // namespace handpick::report
