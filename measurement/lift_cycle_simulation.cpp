#include "measurement/lift_cycle_simulation.h"

#include "bench/mast_lift_spec.h"
#include "bench/payload.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace forkbench {

LiftCycleFeatures calcLiftCycleFeatures(const LiftCycleResult& run, const VehicleSpec& vehicle) {
    const TimeHistory& h = run.loads;
    const std::vector<double>& lift = h.get("carriage_lift_m").values;
    const MastLiftSpec& l = vehicle.mast.lift;
    // The driven stage's slide: the one the cylinders push.
    const std::vector<double>& stage = h.get(l.triplex() ? "middle_slide_m" : "stage_slide_m").values;
    LiftCycleFeatures f;
    f.startLift_m = lift.front();
    f.endLift_m = lift.back();
    f.maxLift_m = *std::max_element(lift.begin(), lift.end());
    for (std::size_t k = 1; k + 1 < lift.size(); ++k) {
        const double v = (lift[k + 1] - lift[k - 1]) / (h.time_s[k + 1] - h.time_s[k - 1]);
        f.maxLiftSpeed_mps = std::max(f.maxLiftSpeed_mps, v);
        f.maxLoweringSpeed_mps = std::max(f.maxLoweringSpeed_mps, -v);
    }
    const auto [lo, hi] = std::minmax_element(stage.begin(), stage.end());
    const double stageRise = *hi - *lo;
    f.chainRatio = stageRise > 1e-3 ? (lift[static_cast<std::size_t>(hi - stage.begin())] -
                                       lift[static_cast<std::size_t>(lo - stage.begin())]) / stageRise
                                    : std::numeric_limits<double>::quiet_NaN();
    f.designChainRatio = l.liftRatio();
    f.staticPressureHand_Pa = calcLiftStatics(vehicle).pressure_Pa;
    f.startPressure_Pa = h.get(l.cylinders.front().name + "_p").values.front();
    for (const LiftCylinderSpec& c : l.cylinders)
        for (double p : h.get(c.name + "_p").values) f.peakPressure_Pa = std::max(f.peakPressure_Pa, p);
    f.minChainTension_N = std::numeric_limits<double>::infinity();
    for (const auto* set : {&l.chains, &l.middle.chains})
        for (const LiftChainSpec& c : *set)
            for (double T : h.get(c.name + "_T").values) {
                f.minChainTension_N = std::min(f.minChainTension_N, T);
                f.maxChainTension_N = std::max(f.maxChainTension_N, T);
            }
    for (const char* stop : {"stage_stop_F", "carriage_stop_F", "middle_stop_F"})
        if (const Channel* c = h.find(stop))
            for (double F : c->values) f.peakStopForce_N = std::max(f.peakStopForce_N, std::abs(F));
    f.stopsAbsorbed_J = h.get("lift_stops_absorbed_J").values.back();
    for (const auto& st : vehicle.stations) {
        const std::vector<double>& fz = h.get("hub_" + st.name + "_Fz").values;
        f.peakHubFz_N[st.name] = *std::max_element(fz.begin(), fz.end());
    }
    return f;
}

LiftCycleOutcome simulateLiftCycle(const VehicleSpec& vehicle, const TestDefinition& test,
                                   const LiftCycleOptions& options) {
    requireTestKind(test, TestKind::LiftCycle, "the lift cycle");
    const Stopwatch stopwatch;
    const VehicleSpec loaded = withPayload(vehicle, test.payload, test.folder + "/test.json: payload");
    const ForkliftModel model(withTestLift(loaded, test, calcLiftCycleRecordStart_s(loaded)),
                              ObstacleDefinition{});
    LiftCycleOutcome out;
    out.run = runLiftCycleTest(model, test, options);
    out.features = calcLiftCycleFeatures(out.run, model.spec());
    out.wallTime_s = stopwatch.elapsed_s();
    return out;
}

}  // namespace forkbench
