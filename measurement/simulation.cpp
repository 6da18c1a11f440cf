#include "measurement/simulation.h"

#include "bench/forklift_model.h"
#include "bench/mast_lift_spec.h"
#include "bench/payload.h"
#include "measurement/obstacle_clearance.h"
#include "bench/static_equilibrium.h"
#include "common/errors.h"
#include "common/stopwatch.h"

#include <cmath>
#include <limits>

namespace forkbench {

namespace {
double pitchOf(const std::vector<Mode>& modes) {
    for (const auto& m : modes)
        if (m.label == "pitch") return m.frequency_hz;
    return std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

SimulationOutcome simulateBumpTest(const VehicleSpec& vehicle, const TestDefinition& test,
                                   const SimulationOptions& options) {
    const Stopwatch stopwatch;
    requireBumpTest(test, "the bump simulation");
    checkObstacleBelowTyreRadii(vehicle, test);
    const ForkliftModel model(withTestLift(withPayload(vehicle, test.payload, test.folder + "/test.json: payload"), test, 0.0),
                              test.obstacle);
    SimulationOutcome out;
    out.run = runBumpTest(model, test, options.bump);
    if (options.computeModes) {
        out.modes = calcModes(linearise(model, out.run.equilibrium), options.maxModeFrequency_hz);
        out.pitchModal_hz = pitchOf(out.modes);
    } else {
        out.pitchModal_hz = std::numeric_limits<double>::quiet_NaN();
    }
    const TimeHistory& ch = out.run.channels;
    const FeatureDefinition definition = featureDefinitionFor(test);
    PeakFeatures peaks = extractPeakFeatures(ch, test, vehicle.wheelbase_m(), definition);
    out.windows = peaks.windows;
    out.pk1 = peaks.pk1;
    out.pk2 = peaks.pk2;
    out.freeFall = std::move(peaks.freeFall);
    if (options.identifyPitchSignal) {
        try {
            std::vector<double> onsets{out.windows.frontImpact_s};
            if (out.windows.rearImpact_s < out.windows.recordEnd_s) onsets.push_back(out.windows.rearImpact_s);
            out.pitchSignal = identifyPitchAndBounce(ch, out.windows.frontImpact_s, onsets, definition.pitch);
        } catch (const ComputationError& e) {
            out.pitchSignalError = e.what();
        }
    } else {
        out.pitchSignalError = "not requested (SimulationOptions::identifyPitchSignal)";
    }
    out.wallTime_s = stopwatch.elapsed_s();
    return out;
}

std::vector<Mode> calcVehicleModes(const VehicleSpec& vehicle, double maxFrequency_hz) {
    const ForkliftModel model(vehicle, ObstacleDefinition{});
    const EquilibriumResult eq = calcStaticEquilibrium(model);
    return calcModes(linearise(model, eq.state), maxFrequency_hz);
}

std::vector<std::pair<double, double>> findLiftoffIntervals(const TimeHistory& loads,
                                                            const WheelStationSpec& station) {
    std::vector<const Channel*> normals;
    for (const auto& t : station.tyres)
        for (const char* surface : {"ground", "obstacle"})
            normals.push_back(&loads.get("tyre_" + t.name + "_" + surface + "_Fn"));
    std::vector<std::pair<double, double>> intervals;
    bool inAir = false;
    for (std::size_t k = 0; k < loads.sampleCount(); ++k) {
        bool airborne = true;
        for (const Channel* c : normals) airborne = airborne && c->values[k] <= 0.0;
        if (airborne && !inAir) intervals.push_back({loads.time_s[k], loads.time_s[k]});
        if (airborne) intervals.back().second = loads.time_s[k];
        inAir = airborne;
    }
    return intervals;
}

}  // namespace forkbench
