#include "operator_station/console/console_page.h"

#include <string_view>

extern const char kConsolePageHtml[];

namespace handpick::console {
namespace {

constexpr std::string_view kControlsBegin = "<!--controls-->";
constexpr std::string_view kControlsEnd = "<!--/controls-->";
constexpr std::string_view kModeMarker = "<body data-console-mode=\"control\">";

// `page` without every section between the controls markers.
std::string WithoutControls(std::string page) {
  for (auto begin = page.find(kControlsBegin); begin != std::string::npos;
       begin = page.find(kControlsBegin, begin)) {
    const auto end = page.find(kControlsEnd, begin);
    if (end == std::string::npos) break;
    page.erase(begin, end + kControlsEnd.size() - begin);
  }
  if (const auto mode = page.find(kModeMarker); mode != std::string::npos) {
    page.replace(mode, kModeMarker.size(), "<body data-console-mode=\"dashboard\">");
  }
  return page;
}

}  // namespace

std::string ConsolePage(bool read_only) {
  std::string page(kConsolePageHtml);
  return read_only ? WithoutControls(std::move(page)) : page;
}

}  // namespace handpick::console
