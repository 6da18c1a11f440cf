#pragma once
/// The pages of the load-case report (reports/load_case_report.h), one function each, drawn
/// with the run report's frame, panels and tables.
#include "reports/load_case_checks.h"
#include "reports/load_case_durability.h"
#include "reports/load_case_inputs.h"
#include "reports/pdf_plot.h"

#include <string>
#include <vector>

namespace forkbench::report {

struct LoadCaseContext {
    const LoadCaseInputs& inputs;
    const std::vector<LoadChannelFigures>& figures;
    const DurabilitySettings& settings;
    const std::vector<LoadCaseCheck>& checks;
    std::string summary;       ///< summariseLoadCase
    std::string generator;     ///< "forkbench 0.1.0 (revision)"
    std::string generatedUtc;
    int pageCount = 0;
    std::string footerLine() const;
};

/// The loads.csv channels the durability table lists: hubs, chassis interfaces, the mast's
/// cylinders, chains, stops and rollers, in that order.
std::vector<std::string> listDurabilityChannels(const LoadCaseInputs& inputs);

/// Whether the run has mast mechanism channels (a lift or held tilt cylinders) for the mast pages.
bool hasMastPages(const LoadCaseInputs& inputs);

void drawLoadCaseTitlePage(plot::PdfDocument& doc, const LoadCaseContext& context);
/// Hub forces of every station, the braking run's speed and deceleration or the axle mounts.
void drawLoadCaseWheelsPage(plot::PdfDocument& doc, const LoadCaseContext& context);
/// The lift's motion, pressures, cylinder and chain forces, end stops.
void drawLoadCaseLiftPage(plot::PdfDocument& doc, const LoadCaseContext& context);
/// The mast's interface to the chassis, the tilt cylinders and the roller loads.
void drawLoadCaseMastPage(plot::PdfDocument& doc, const LoadCaseContext& context);
void drawLoadCaseDurabilityPage(plot::PdfDocument& doc, const LoadCaseContext& context);

}  // namespace forkbench::report
