#pragma once
/// One simulated test, as `simulate`, the calibration and the diagnosis all need it: the
/// bump run, the linearised modes and the features of the simulated channels, computed
/// exactly as on measured data.
#include "bench/bump_test.h"
#include "bench/modal_analysis.h"
#include "bench/vehicle_spec.h"
#include "measurement/features.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench {

struct SimulationOptions {
    BumpTestOptions bump;
    bool computeModes = true;
    /// Run the measured-data pitch estimator on the simulated hubs (`pitchSignal`); the
    /// calibration's evaluations, which use the modal pitch, switch it off.
    bool identifyPitchSignal = true;
    double maxModeFrequency_hz = 30.0;
};

struct SimulationOutcome {
    BumpTestResult run;
    std::vector<Mode> modes;
    FeatureWindows windows;
    SignalPeak pk1, pk2;
    std::vector<FreeFallPlateau> freeFall;
    /// The linearised mode labelled pitch (NaN when modes were not computed).
    double pitchModal_hz = 0;
    /// The measured-data estimator applied to the simulated hubs; empty with the reason
    /// in `pitchSignalError` when the signal shows fewer than two lines.
    std::optional<PitchIdentification> pitchSignal;
    std::string pitchSignalError;
    double wallTime_s = 0;
};

/// @throws ComputationError (failed equilibrium or integration) or InputError.
SimulationOutcome simulateBumpTest(const VehicleSpec& vehicle, const TestDefinition& test,
                                   const SimulationOptions& options = {});

/// Equilibrium and modes only (the `modes` command).
std::vector<Mode> calcVehicleModes(const VehicleSpec& vehicle, double maxFrequency_hz = 30.0);

/// Lift-off intervals per wheel station in `loads`: spans where every tyre of the station
/// has zero normal force on ground and obstacle, as [first, last] sample times.
std::vector<std::pair<double, double>> findLiftoffIntervals(const TimeHistory& loads,
                                                            const WheelStationSpec& station);

}  // namespace forkbench
