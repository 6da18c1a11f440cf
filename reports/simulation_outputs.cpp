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

json makeSimulationSummary(const VehicleSpec& vehicle, const TestDefinition& test, const SimulationOutcome& o) {
    json hub = json::object(), tyre = json::object(), liftoff = json::object();
    for (const auto& st : o.run.statics) {
        hub[st.station] = st.hubForce_N;
        tyre[st.station] = st.tyreLoad_N;
    }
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
    double weight = 0;
    for (const auto& st : o.run.statics) weight += st.tyreLoad_N;
    return {{"vehicle", vehicle.name},
            {"test", test.name},
            {"static_hub_force_N", hub},
            {"static_tyre_load_N", tyre},
            {"static_total_tyre_load_N", weight},
            {"weight_N", vehicle.totalMass_kg() * vehicle.gravity_mps2},
            {"rolling_radius_m", o.run.rollingRadius_m},
            {"modes", makeModesJson(o.modes, false)},
            {"features", features},
            {"free_fall_plateaus_s", freeFall},
            {"liftoff_intervals_s", liftoff},
            {"record_start_sim_s", o.run.recordStart_s},
            {"sim_time_s", o.run.simulatedTime_s}};
}

void removeSimulationOutputs(const std::string& outDir) {
    removeEarlierResults(outDir, {"channels.csv", "loads.csv", "summary.json", "timing.json"});
}

void writeSimulationOutputs(const std::string& outDir, const VehicleSpec& vehicle, const TestDefinition& test,
                            const SimulationOutcome& o) {
    makeDirectories(outDir);
    writeTimeHistoryCsv(outDir + "/channels.csv", o.run.channels, false);
    writeTimeHistoryCsv(outDir + "/loads.csv", o.run.loads, true);
    writeJsonFile(outDir + "/summary.json", makeSimulationSummary(vehicle, test, o));
    writeJsonFile(outDir + "/timing.json",
                  json{{"wall_time_s", o.wallTime_s}, {"steps", o.run.steps}, {"evaluations", 1}});
}

}  // namespace forkbench
