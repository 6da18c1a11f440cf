#include "campaign/case_results.h"

#include "common/number_format.h"
#include "loads/fatigue_damage.h"
#include "loads/rainflow.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

CaseResults extractCaseResults(const VehicleSpec& vehicle, const SimulationOutcome& o) {
    CaseResults r;
    r.pk1_mps2 = o.pk1.value_mps2;
    r.pk2_mps2 = o.pk2.value_mps2;
    if (std::isfinite(o.pitchModal_hz)) r.pitchModal_hz = o.pitchModal_hz;
    if (o.pitchSignal) {
        r.pitchLine_hz = o.pitchSignal->pitch_hz;
        r.bounceLine_hz = o.pitchSignal->bounce_hz;
    }
    const TimeHistory& loads = o.run.loads;
    for (const WheelStationSpec& st : vehicle.stations) {
        const std::string hub = vehicle.bushing(st.bushing).child_frame_load_name;
        const std::vector<double>& magnitude = loads.get(hub + "_Fmag").values;
        const double peak = magnitude.empty() ? 0.0 : *std::max_element(magnitude.begin(), magnitude.end());
        if (peak > r.hubPeak_N) {
            r.hubPeak_N = peak;
            r.hubPeakStation = st.name;
        }
        const double del = calcDamageEquivalentLoad(findRainflowCycles(loads.get(hub + "_Fz").values),
                                                    kCampaignDelExponent, kCampaignDelCycles);
        r.hubDel_N = std::max(r.hubDel_N, del);
        if (st.axle == "front")
            for (const auto& [begin, end] : findLiftoffIntervals(loads, st))
                if (!r.frontLiftoff_s || begin < *r.frontLiftoff_s) r.frontLiftoff_s = begin;
    }
    return r;
}

const std::vector<std::string>& caseResultColumns() {
    static const std::vector<std::string> columns{"pk1_mps2",       "pk2_mps2",         "pitch_modal_hz",
                                                  "pitch_line_hz",  "bounce_line_hz",   "hub_peak_N",
                                                  "hub_peak_station", "front_liftoff_s", "hub_del_m5_N"};
    return columns;
}

std::vector<std::string> caseResultCells(const CaseResults& r) {
    auto cell = [](const std::optional<double>& x) { return x ? formatNumber(*x) : std::string(); };
    return {formatNumber(r.pk1_mps2), formatNumber(r.pk2_mps2), cell(r.pitchModal_hz), cell(r.pitchLine_hz),
            cell(r.bounceLine_hz),    formatNumber(r.hubPeak_N), r.hubPeakStation,      cell(r.frontLiftoff_s),
            formatNumber(r.hubDel_N)};
}

}  // namespace forkbench
