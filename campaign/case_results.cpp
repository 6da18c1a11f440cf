#include "campaign/case_results.h"

#include "common/number_format.h"
#include "loads/fatigue_damage.h"
#include "loads/rainflow.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace forkbench {

namespace {

/// The largest hub force magnitude of the record and its station, and the largest of the
/// stations' hub Fz DELs.
struct HubFigures {
    double peak_N = 0;
    std::string station;
    double del_N = 0;
};

HubFigures calcHubFigures(const VehicleSpec& vehicle, const TimeHistory& loads) {
    HubFigures f;
    for (const WheelStationSpec& st : vehicle.stations) {
        const std::string hub = vehicle.bushing(st.bushing).child_frame_load_name;
        const std::vector<double>& magnitude = loads.get(hub + "_Fmag").values;
        const double peak = magnitude.empty() ? 0.0 : *std::max_element(magnitude.begin(), magnitude.end());
        if (peak > f.peak_N) {
            f.peak_N = peak;
            f.station = st.name;
        }
        f.del_N = std::max(f.del_N, calcDamageEquivalentLoad(findRainflowCycles(loads.get(hub + "_Fz").values),
                                                             kCampaignDelExponent, kCampaignDelCycles));
    }
    return f;
}

std::string cell(const std::optional<double>& x) { return x ? formatNumber(*x) : std::string(); }
/// A figure that is NaN when it is not there (a line not found, a stop never reached).
std::string cell(double x) { return std::isfinite(x) ? formatNumber(x) : std::string(); }

void appendHubCells(const HubFigures& h, std::vector<std::string>& cells) {
    cells.push_back(formatNumber(h.peak_N));
    cells.push_back(h.station);
}

}  // namespace

const std::vector<std::string>& caseResultColumns(TestKind kind) {
    static const std::vector<std::string> bump{"pk1_mps2",       "pk2_mps2",         "pitch_modal_hz",
                                               "pitch_line_hz",  "bounce_line_hz",   "hub_peak_N",
                                               "hub_peak_station", "front_liftoff_s", "hub_del_m5_N"};
    static const std::vector<std::string> braking{"stopping_distance_m", "mean_deceleration_mps2",
                                                  "peak_deceleration_mps2", "hub_peak_N", "hub_peak_station",
                                                  "hub_del_m5_N"};
    static const std::vector<std::string> lift{"max_lift_m",          "max_lift_speed_mps", "peak_pressure_Pa",
                                               "max_chain_tension_N", "peak_stop_force_N",  "hub_peak_N",
                                               "hub_peak_station",    "hub_del_m5_N"};
    switch (kind) {
        case TestKind::Braking: return braking;
        case TestKind::LiftCycle: return lift;
        case TestKind::Bump: break;
    }
    return bump;
}

std::vector<std::string> caseResultCells(const VehicleSpec& vehicle, const SimulationOutcome& o) {
    std::optional<double> pitchModal, pitchLine, bounceLine, frontLiftoff;
    if (std::isfinite(o.pitchModal_hz)) pitchModal = o.pitchModal_hz;
    if (o.pitchSignal) {
        pitchLine = o.pitchSignal->pitch_hz;
        bounceLine = o.pitchSignal->bounce_hz;
    }
    for (const WheelStationSpec& st : vehicle.stations)
        if (st.axle == "front")
            for (const auto& [begin, end] : findLiftoffIntervals(o.run.loads, st))
                if (!frontLiftoff || begin < *frontLiftoff) frontLiftoff = begin;
    const HubFigures hub = calcHubFigures(vehicle, o.run.loads);
    std::vector<std::string> cells{formatNumber(o.pk1.value_mps2), formatNumber(o.pk2.value_mps2), cell(pitchModal),
                                   cell(pitchLine), cell(bounceLine)};
    appendHubCells(hub, cells);
    cells.push_back(cell(frontLiftoff));
    cells.push_back(formatNumber(hub.del_N));
    return cells;
}

std::vector<std::string> caseResultCells(const VehicleSpec& vehicle, const BrakingOutcome& o) {
    const BrakingFeatures& f = o.features;
    const HubFigures hub = calcHubFigures(vehicle, o.run.loads);
    std::vector<std::string> cells{formatNumber(f.stoppingDistance_m), cell(f.meanDeceleration_mps2),
                                   formatNumber(f.peakDeceleration_mps2)};
    appendHubCells(hub, cells);
    cells.push_back(formatNumber(hub.del_N));
    return cells;
}

std::vector<std::string> caseResultCells(const VehicleSpec& vehicle, const LiftCycleOutcome& o) {
    const LiftCycleFeatures& f = o.features;
    const HubFigures hub = calcHubFigures(vehicle, o.run.loads);
    std::vector<std::string> cells{formatNumber(f.maxLift_m), formatNumber(f.maxLiftSpeed_mps),
                                   formatNumber(f.peakPressure_Pa), formatNumber(f.maxChainTension_N),
                                   formatNumber(f.peakStopForce_N)};
    appendHubCells(hub, cells);
    cells.push_back(formatNumber(hub.del_N));
    return cells;
}

}  // namespace forkbench
