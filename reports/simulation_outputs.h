#pragma once
/// The files `simulate` and `modes` write (docs/interface.md): channels.csv in the rig's
/// layout, loads.csv, summary.json, timing.json and modes.json. Every result file is
/// written atomically; wall-clock figures go to timing.json only, so results are
/// byte-identical for the same inputs.
#include "measurement/braking_simulation.h"
#include "measurement/lift_cycle_simulation.h"
#include "measurement/simulation.h"

#include <nlohmann/json.hpp>

#include <string>

namespace forkbench {

nlohmann::json makeModesJson(const std::vector<Mode>& modes, bool withShapes);
nlohmann::json makeSimulationSummary(const VehicleSpec& vehicle, const TestDefinition& test,
                                     const SimulationOutcome& outcome);
/// Removes the files writeSimulationOutputs writes, left in `outDir` by an earlier run.
void removeSimulationOutputs(const std::string& outDir);
/// Writes channels.csv, loads.csv, summary.json, timing.json into `outDir`.
void writeSimulationOutputs(const std::string& outDir, const VehicleSpec& vehicle, const TestDefinition& test,
                            const SimulationOutcome& outcome);

/// summary.json of a braking test: statics, the braking figures, no bump features.
nlohmann::json makeBrakingSummary(const VehicleSpec& vehicle, const TestDefinition& test, const BrakingOutcome& outcome);
/// Writes channels.csv, loads.csv, motion.csv (the truck's speed, distance and
/// deceleration), summary.json and timing.json of a braking test into `outDir`.
void writeBrakingOutputs(const std::string& outDir, const VehicleSpec& vehicle, const TestDefinition& test,
                         const BrakingOutcome& outcome);

/// summary.json of a lift cycle: statics and the lift figures.
nlohmann::json makeLiftCycleSummary(const VehicleSpec& vehicle, const TestDefinition& test,
                                    const LiftCycleOutcome& outcome);
/// Writes channels.csv, loads.csv (the lift's channels included), summary.json and
/// timing.json of a lift cycle into `outDir`.
void writeLiftCycleOutputs(const std::string& outDir, const VehicleSpec& vehicle, const TestDefinition& test,
                           const LiftCycleOutcome& outcome);

}  // namespace forkbench
