#include "reports/simulation_outputs.h"

#include "common/file_output.h"
#include "common/output_folder.h"

#include <cmath>

namespace forkbench {

using nlohmann::json;

namespace {
json numberOrNull(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }
}  // namespace

json makeModesJson(const std::vector<Mode>& modes, bool withShapes) {
    json list = json::array();
    for (const auto& m : modes) {
        json j = {{"label", m.label},
                  {"frequency_hz", m.frequency_hz},
                  {"undamped_hz", m.undamped_hz},
                  {"damping_ratio", m.damping_ratio}};
        if (withShapes) j["shape"] = m.shape;
        list.push_back(j);
    }
    return list;
}

namespace {
/// The statics of either kind of run: hub force and tyre load per station, their sum, and
/// the weight of truck and payload.
void addStatics(json& summary, const VehicleSpec& vehicle, const TestDefinition& test,
                const std::vector<StationStatics>& statics) {
    json hub = json::object(), tyre = json::object();
    double weight = 0;
    for (const auto& st : statics) {
        hub[st.station] = st.hubForce_N;
        tyre[st.station] = st.tyreLoad_N;
        weight += st.tyreLoad_N;
    }
    summary["static_hub_force_N"] = hub;
    summary["static_tyre_load_N"] = tyre;
    summary["static_total_tyre_load_N"] = weight;
    summary["weight_N"] = (vehicle.totalMass_kg() + test.payload.mass_kg) * vehicle.gravity_mps2;  // with the payload
}
}  // namespace

json makeSimulationSummary(const VehicleSpec& vehicle, const TestDefinition& test, const SimulationOutcome& o) {
    json liftoff = json::object();
    for (const auto& station : vehicle.stations) {
        json intervals = json::array();
        for (const auto& [a, b] : findLiftoffIntervals(o.run.loads, station)) intervals.push_back({a, b});
        liftoff[station.name] = intervals;
    }
    json features = {{"pk1_mps2", o.pk1.value_mps2},
                     {"t_pk1_s", o.pk1.time_s},
                     {"pk2_mps2", o.pk2.value_mps2},
                     {"t_pk2_s", o.pk2.time_s},
                     {"pitch_hz", numberOrNull(o.pitchModal_hz)},
                     {"pitch_signal_hz", o.pitchSignal ? json(o.pitchSignal->pitch_hz) : json(nullptr)},
                     {"bounce_signal_hz", o.pitchSignal ? json(o.pitchSignal->bounce_hz) : json(nullptr)},
                     {"front_impact_s", o.windows.frontImpact_s},
                     {"rear_impact_s", o.windows.rearImpact_s}};
    if (!o.pitchSignal) features["pitch_signal_error"] = o.pitchSignalError;
    json freeFall = json::array();
    for (const auto& p : o.freeFall) freeFall.push_back({p.begin_s, p.end_s});
    json summary = {{"vehicle", vehicle.name}, {"test", test.name}, {"kind", toString(test.kind)}};
    addStatics(summary, vehicle, test, o.run.statics);
    summary.update(json{{"rolling_radius_m", o.run.rollingRadius_m},
            {"modes", makeModesJson(o.modes, false)},
            {"features", features},
            {"free_fall_plateaus_s", freeFall},
            {"liftoff_intervals_s", liftoff},
            {"record_start_sim_s", o.run.recordStart_s},
            {"sim_time_s", o.run.simulatedTime_s}});
    return summary;
}

namespace {
/// What the summaries of the braking and lift runs open with: names, kind, statics, payload.
json startRunSummary(const VehicleSpec& vehicle, const TestDefinition& test, const std::vector<StationStatics>& statics) {
    json summary = {{"vehicle", vehicle.name}, {"test", test.name}, {"kind", toString(test.kind)}};
    addStatics(summary, vehicle, test, statics);
    summary["payload_kg"] = test.payload.mass_kg;
    return summary;
}
}  // namespace

json makeBrakingSummary(const VehicleSpec& vehicle, const TestDefinition& test, const BrakingOutcome& o) {
    const BrakingFeatures& f = o.features;
    json summary = startRunSummary(vehicle, test, o.run.statics);
    summary["rolling_radius_m"] = o.run.rollingRadius_m;
    summary["braking"] = {{"start_s", test.braking.start_s},
                          {"demand", test.braking.demand},
                          {"speed_at_brake_mps", f.speedAtBrake_mps},
                          {"stop_time_s", numberOrNull(f.stopTime_s)},
                          {"stopping_distance_m", f.stoppingDistance_m},
                          {"mean_deceleration_mps2", numberOrNull(f.meanDeceleration_mps2)},
                          {"peak_deceleration_mps2", f.peakDeceleration_mps2},
                          {"peak_hub_Fx_N", f.peakHubFx_N},
                          {"peak_hub_Fz_N", f.peakHubFz_N}};
    summary.update(json{{"record_start_sim_s", o.run.recordStart_s}, {"sim_time_s", o.run.simulatedTime_s}});
    return summary;
}

json makeLiftCycleSummary(const VehicleSpec& vehicle, const TestDefinition& test, const LiftCycleOutcome& o) {
    const LiftCycleFeatures& f = o.features;
    json summary = startRunSummary(vehicle, test, o.run.statics);
    summary["lift"] = {{"start_lift_m", f.startLift_m},
                       {"end_lift_m", f.endLift_m},
                       {"max_lift_m", f.maxLift_m},
                       {"max_lift_speed_mps", f.maxLiftSpeed_mps},
                       {"max_lowering_speed_mps", f.maxLoweringSpeed_mps},
                       {"chain_ratio", numberOrNull(f.chainRatio)},
                       {"design_chain_ratio", f.designChainRatio},
                       {"static_pressure_hand_Pa", f.staticPressureHand_Pa},
                       {"start_pressure_Pa", f.startPressure_Pa},
                       {"peak_pressure_Pa", f.peakPressure_Pa},
                       {"min_chain_tension_N", f.minChainTension_N},
                       {"max_chain_tension_N", f.maxChainTension_N},
                       {"peak_stop_force_N", f.peakStopForce_N},
                       {"stops_absorbed_J", f.stopsAbsorbed_J},
                       {"peak_hub_Fz_N", f.peakHubFz_N}};
    summary.update(json{{"record_start_sim_s", o.run.recordStart_s}, {"sim_time_s", o.run.simulatedTime_s}});
    return summary;
}

namespace {
/// The files of every kind of run: channels.csv, loads.csv, summary.json, timing.json.
void writeRunFiles(const std::string& outDir, const TimeHistory& channels, const TimeHistory& loads,
                   const json& summary, double wallTime_s, long steps) {
    makeDirectories(outDir);
    writeTimeHistoryCsv(outDir + "/channels.csv", channels, false);
    writeTimeHistoryCsv(outDir + "/loads.csv", loads, true);
    writeJsonFile(outDir + "/summary.json", summary);
    writeJsonFile(outDir + "/timing.json", json{{"wall_time_s", wallTime_s}, {"steps", steps}, {"evaluations", 1}});
}
}  // namespace

void writeBrakingOutputs(const std::string& outDir, const VehicleSpec& vehicle, const TestDefinition& test,
                         const BrakingOutcome& o) {
    writeRunFiles(outDir, o.run.channels, o.run.loads, makeBrakingSummary(vehicle, test, o), o.wallTime_s, o.run.steps);
    writeTimeHistoryCsv(outDir + "/motion.csv", o.run.motion, true);
}

void writeLiftCycleOutputs(const std::string& outDir, const VehicleSpec& vehicle, const TestDefinition& test,
                           const LiftCycleOutcome& o) {
    writeRunFiles(outDir, o.run.channels, o.run.loads, makeLiftCycleSummary(vehicle, test, o), o.wallTime_s, o.run.steps);
}

void removeSimulationOutputs(const std::string& outDir) {
    removeEarlierResults(outDir, {"channels.csv", "loads.csv", "motion.csv", "summary.json", "timing.json"});
}

void writeSimulationOutputs(const std::string& outDir, const VehicleSpec& vehicle, const TestDefinition& test,
                            const SimulationOutcome& o) {
    writeRunFiles(outDir, o.run.channels, o.run.loads, makeSimulationSummary(vehicle, test, o), o.wallTime_s,
                  o.run.steps);
}

}  // namespace forkbench
