// The report's figures as data: one JSON document, or CSV in long form (figure, series, x, y:
// one row per plotted value) that a spreadsheet can pivot.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "shared/harvest_log/harvest_figures.h"

namespace handpick::report {

nlohmann::json FiguresToJson(const harvest_log::HarvestFigures& figures);
std::string FiguresToCsv(const harvest_log::HarvestFigures& figures);

}  // namespace handpick::report
