#pragma once
/// The campaign table's figures of one case, from its simulation: the study's peaks, the
/// body lines (linearised pitch mode and the lines identified from the simulated hub
/// signals), the largest hub force and where, the front axle's first lift-off, and the
/// damage-equivalent load of the hub vertical forces.
#include "measurement/simulation.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// The DEL's S-N slope and equivalent cycle count: m = 5 (the usual slope for forged and
/// machined steel parts, Haibach's FKM guideline), n_eq = 1e6.
inline constexpr double kCampaignDelExponent = 5.0;
inline constexpr double kCampaignDelCycles = 1e6;

struct CaseResults {
    double pk1_mps2 = 0, pk2_mps2 = 0;
    std::optional<double> pitchModal_hz, pitchLine_hz, bounceLine_hz;
    double hubPeak_N = 0;
    std::string hubPeakStation;
    std::optional<double> frontLiftoff_s;  ///< record time of the first front lift-off
    double hubDel_N = 0;                   ///< the largest of the stations' Fz DELs
};

/// @throws InputError when loads.csv lacks a station's hub channels.
CaseResults extractCaseResults(const VehicleSpec& vehicle, const SimulationOutcome& outcome);

/// The table's result columns, in order (after case, status and the inputs).
const std::vector<std::string>& caseResultColumns();
/// The cells of those columns; empty cells for a value that is not there.
std::vector<std::string> caseResultCells(const CaseResults& r);

}  // namespace forkbench
