// The report's figures as data: one JSON document, or CSV in long form (figure, series, x, y:
// one row per plotted value) that a spreadsheet can pivot.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "operator_station/monitor/report/harvest_figures.h"

namespace handpick::report {

nlohmann::json FiguresToJson(const HarvestFigures& figures);
std::string FiguresToCsv(const HarvestFigures& figures);

}  // namespace handpick::report
