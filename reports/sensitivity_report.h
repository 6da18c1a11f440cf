#pragma once
/// sensitivity.pdf of a Saltelli campaign: for each result of sensitivity.json (pk1, pk2,
/// the body lines, the hub peak and DEL) a bar chart of every parameter's first-order and
/// total Sobol index with its 95 % bootstrap interval, so an engineer sees at a glance which
/// estimated terms the loads depend on, alone and through interactions (total minus first
/// order), and how sure the estimate is.
#include <nlohmann/json.hpp>

#include <string>

namespace forkbench {

/// Writes the PDF (write-and-rename) from the contents of sensitivity.json.
/// @param generator  printed in the footer ("forkbench <version> (<git revision>)")
void writeSensitivityReport(const nlohmann::json& sensitivity, const std::string& pdfPath,
                            const std::string& generator);

}  // namespace forkbench
