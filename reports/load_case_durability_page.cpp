#include "reports/load_case_pages.h"

#include "reports/report_pages.h"

#include <algorithm>

namespace forkbench::report {

using namespace plot;

std::vector<std::string> listDurabilityChannels(const LoadCaseInputs& in) {
    std::vector<std::string> names;
    for (const char* component : {"_Fz", "_Fx", "_Fmag"})
        for (const auto& s : in.names.stations) names.push_back("hub_" + s + component);
    for (const char* mount : {"mount_FL_Fz", "mount_FR_Fz", "mount_RL_Fz", "mount_RR_Fz", "pivot_rear_Fz", "mast_Fx",
                              "mast_Fz", "mast_My", "forks_Fx", "forks_Fz", "forks_My"})
        names.push_back(mount);
    for (const auto& t : in.names.heldCylinders) names.push_back(t + "_F");
    for (const auto& l : in.names.liftCylinders) {
        names.push_back(l + "_F");
        names.push_back(l + "_p");
    }
    for (const auto& chain : in.names.chains) names.push_back(chain + "_T");
    for (const char* part : {"middle_stop_F", "stage_stop_F", "carriage_stop_F", "middle_rollers_lower_Fx",
                             "middle_rollers_upper_Fx", "stage_rollers_lower_Fx", "stage_rollers_upper_Fx",
                             "carriage_rollers_lower_Fx", "carriage_rollers_upper_Fx"})
        names.push_back(part);
    return names;
}

namespace {

/// The unit the table prints a channel in, and the factor from the CSV's SI unit.
std::pair<std::string, double> tableUnit(const std::string& unit) {
    if (unit == "N") return {"kN", 1e-3};
    if (unit == "N m") return {"kN m", 1e-3};
    if (unit == "Pa") return {"MPa", 1e-6};
    return {unit, 1.0};
}

}  // namespace

void drawLoadCaseDurabilityPage(PdfDocument& doc, const LoadCaseContext& c) {
    const auto& settings = c.settings;
    const double top = drawPageFrame(
        doc, c.footerLine(), c.pageCount, "Durability: extremes, rainflow, DEL",
        "Per channel of this one load case: its extremes with their instants, the ASTM E1049-85 rainflow count "
        "(no hysteresis gate, residue as half cycles) with its largest range and cycle count, and DEL = "
        "(sum n_i S_i^m / n_eq)^(1/m) per S-N exponent m, n_eq = " +
            formatSignificant(settings.equivalentCycles, 3) +
            " cycles: the constant-amplitude range that does the same damage. The same chain as `forkbench "
            "loads` on loads.csv; the figures are in load_case_durability.csv beside the PDF.",
        {"loads.csv", "<report>_data/load_case_durability.csv"});
    std::vector<TableColumn> cols{{"channel", 40, 0}, {"unit", 10, 0},   {"max", 15, 1},   {"at [s]", 11, 1},
                                  {"min", 15, 1},     {"at [s]", 11, 1}, {"range", 15, 1}, {"cycles", 12, 1}};
    const double delWidth = std::max(12.0, (PageLayout::right - PageLayout::left - 129) /
                                               std::max<std::size_t>(1, settings.snExponents.size()));
    for (double m : settings.snExponents) cols.push_back({"DEL m=" + formatSignificant(m, 3), delWidth, 1});
    std::vector<std::vector<Cell>> rows;
    for (const LoadChannelFigures& f : c.figures) {
        const auto [unit, scale] = tableUnit(f.unit);
        std::vector<Cell> r{{f.name},
                            {unit},
                            {formatSignificant(f.max * scale, 4)},
                            {formatFixed(f.maxTime_s, 3)},
                            {formatSignificant(f.min * scale, 4)},
                            {formatFixed(f.minTime_s, 3)},
                            {formatSignificant(f.largestRange * scale, 4)},
                            {formatFixed(f.cycles, 1)}};
        for (double del : f.del) r.push_back({formatSignificant(del * scale, 3)});
        rows.push_back(r);
    }
    if (rows.empty()) {
        drawNotRun(doc, {PageLayout::left, top - 80, PageLayout::right, top - 10}, "Durability",
                   "none of the listed channels is in loads.csv");
        return;
    }
    const double rowHeight = std::min(4.2, (top - 4 - PageLayout::contentBottom) / (rows.size() + 1.0));
    doc.table(PageLayout::left, top - 4, cols, rows, rowHeight, std::min(TextSize::table, 0.55 * rowHeight));
}

}  // namespace forkbench::report
