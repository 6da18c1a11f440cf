#pragma once
/// The campaign table's figures of one case, from its simulation; a campaign's cases all run
/// one test kind and the table's result columns are that kind's (docs/interface.md 3.13):
/// - bump: the study's peaks, the body lines (linearised pitch mode and the lines identified
///   from the simulated hub signals), the largest hub force and where, the front axle's first
///   lift-off, and the damage-equivalent load of the hub vertical forces;
/// - braking: the stopping distance, the mean fully developed and the peak deceleration, and
///   the hub figures;
/// - lift cycle: the highest lift and its fastest rise, the peak lift pressure, the chains'
///   largest tension, the end stops' largest force, and the hub figures.
#include "common/test_definition.h"
#include "measurement/braking_simulation.h"
#include "measurement/lift_cycle_simulation.h"
#include "measurement/simulation.h"

#include <string>
#include <vector>

namespace forkbench {

/// The DEL's S-N slope and equivalent cycle count: m = 5 (the usual slope for forged and
/// machined steel parts, Haibach's FKM guideline), n_eq = 1e6.
inline constexpr double kCampaignDelExponent = 5.0;
inline constexpr double kCampaignDelCycles = 1e6;

/// The table's result columns of a kind, in order (after case, status and the inputs).
const std::vector<std::string>& caseResultColumns(TestKind kind);

/// The cells of those columns; empty cells for a value that is not there.
/// @throws InputError when loads.csv lacks a station's hub channels.
std::vector<std::string> caseResultCells(const VehicleSpec& vehicle, const SimulationOutcome& bump);
std::vector<std::string> caseResultCells(const VehicleSpec& vehicle, const BrakingOutcome& braking);
std::vector<std::string> caseResultCells(const VehicleSpec& vehicle, const LiftCycleOutcome& lift);

}  // namespace forkbench
