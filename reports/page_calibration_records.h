#pragma once
/// The calibration page's table of the records before and after (page_calibration.cpp).
#include "reports/pdf_plot.h"

#include <nlohmann/json.hpp>

namespace forkbench::report {

/// Before and after for every channel of calibration.json's record section, on the fitted and
/// the held-out half. Returns the table's bottom; a note when calibration.json has none.
double drawRecordTable(plot::PdfDocument& doc, const nlohmann::json& cal, double top);

}  // namespace forkbench::report
