#pragma once
/// sensitivity.pdf of a Saltelli campaign: for each result of sensitivity.json (pk1, pk2,
/// the body lines, the hub peak and DEL) a bar chart of every parameter's first-order and
/// total Sobol index with its 95 % bootstrap interval, so an engineer sees at a glance which
/// estimated terms the loads depend on, alone and through interactions (total minus first
/// order), and how sure the estimate is.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

/// The campaign table's results a sensitivity study analyses, in the order an engineer reads
/// them, with what each is for the charts' titles: a bump campaign's pk1, pk2 and both body
/// lines, a braking campaign's stopping distance and mean deceleration, a lift-cycle
/// campaign's highest lift, peak pressure and largest chain tension, and every kind's hub
/// peak and hub DEL (a campaign analyses those among its kind's columns).
struct SensitivityOutput {
    std::string column;  ///< as campaign.csv names it
    std::string description;
};
const std::vector<SensitivityOutput>& sensitivityOutputs();

/// Writes the PDF (write-and-rename) from the contents of sensitivity.json.
/// @param generator  printed in the footer ("forkbench <version> (<git revision>)")
void writeSensitivityReport(const nlohmann::json& sensitivity, const std::string& pdfPath,
                            const std::string& generator);

}  // namespace forkbench
