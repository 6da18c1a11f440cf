#include "reports/load_case_checks.h"

#include "reports/pdf_plot.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

using plot::formatFixed;
using plot::formatPercent;

namespace {

double number(const LoadCaseInputs& in, const std::vector<std::string>& path) {
    return findSummaryNumber(in.run.summary, path);
}

/// The largest value of `channel` in loads.csv, NaN when absent.
double largest(const LoadCaseInputs& in, const std::string& channel) {
    const Channel* c = in.run.loads->find(channel);
    if (!c || c->values.empty()) return NAN;
    return *std::max_element(c->values.begin(), c->values.end());
}

/// The largest hub force magnitude of any station over its magnitude at rest, for the summary sentence.
std::string findHighestHubLoad(const LoadCaseInputs& in) {
    double peak = NAN, atRest = NAN;
    std::string station;
    for (const std::string& s : in.names.stations) {
        const double p = largest(in, "hub_" + s + "_Fmag");
        if (std::isfinite(p) && !(p <= peak)) {
            peak = p;
            station = s;
            atRest = number(in, {"static_hub_force_N", s});
        }
    }
    if (!std::isfinite(peak)) return "";
    std::string text = "the highest hub |F| " + formatFixed(peak / 1000, 1) + " kN (" + station;
    if (std::isfinite(atRest) && atRest > 0) text += ", " + formatFixed(peak / atRest, 2) + " x its |F| at rest";
    return text + ")";
}

LoadCaseCheck relative(const std::string& what, double value, double expected, double tolerance,
                       const std::string& unit, double scale, int decimals) {
    const double error = (value - expected) / expected;
    return {what, formatFixed(value * scale, decimals) + " " + unit + " (" + formatPercent(100 * error, 3) + ")",
            formatFixed(expected * scale, decimals) + " " + unit + " ± " + formatFixed(100 * tolerance, 1) + " %",
            std::isfinite(error) && std::abs(error) <= tolerance};
}

}  // namespace

std::vector<LoadCaseCheck> checkLoadCase(const LoadCaseInputs& in) {
    std::vector<LoadCaseCheck> checks;
    // Statics: the equilibrium's tyre loads carry the truck and its payload.
    checks.push_back(relative("tyre loads at rest carry the weight", number(in, {"static_total_tyre_load_N"}),
                              number(in, {"weight_N"}), 1e-3, "kN", 1e-3, 2));
    if (!in.names.lift) return checks;
    // The lift block of summary.json is a lift cycle's; a braking or bump run on the raised
    // lift has the channels only.
    const double atRest = number(in, {"lift", "start_pressure_Pa"}), hand = number(in, {"lift", "static_pressure_hand_Pa"});
    if (std::isfinite(atRest) && std::isfinite(hand))
        checks.push_back(relative("lift pressure at rest = hand statics (weight / area / chains)", atRest,
                                  hand, 0.01, "MPa", 1e-6, 3));
    double slackest = INFINITY;
    std::string slackChain;
    for (const std::string& chain : in.names.chains) {
        const Channel* c = in.run.loads->find(chain + "_T");
        for (double t : c->values)
            if (t < slackest) {
                slackest = t;
                slackChain = chain;
            }
    }
    if (!in.names.chains.empty())
        checks.push_back({"chains only pull", "lowest " + formatFixed(slackest / 1000, 3) + " kN (" + slackChain + ")",
                          ">= 0", slackest >= 0});
    // The chain ratio is the design's (2 duplex, 3 triplex); a lift cycle's summary has both.
    const double ratio = number(in, {"lift", "chain_ratio"}), design = number(in, {"lift", "design_chain_ratio"});
    if (std::isfinite(ratio))
        checks.push_back(relative("chain ratio: carriage travel / driven stage's travel", ratio,
                                  std::isfinite(design) ? design : 2.0, 0.02, "", 1.0, 3));
    if (const Channel* w = in.run.loads->find("lift_stops_absorbed_J"); w && !w->values.empty()) {
        const auto [least, absorbed] = std::minmax_element(w->values.begin(), w->values.end());
        checks.push_back({"end stops only absorb work", formatFixed(*least, 2) + " to " + formatFixed(*absorbed, 2) + " J",
                          "never below 0 J", *least >= -1e-9 * std::max(1.0, *absorbed)});
    }
    return checks;
}

bool allChecksPass(const std::vector<LoadCaseCheck>& checks) {
    return std::all_of(checks.begin(), checks.end(), [](const LoadCaseCheck& c) { return c.pass; });
}

std::string summariseLoadCase(const LoadCaseInputs& in) {
    const double payload = number(in, {"payload_kg"});
    const std::string with = std::isfinite(payload) && payload > 0 ? " with " + formatFixed(payload, 0) + " kg" : "";
    const std::string hubs = findHighestHubLoad(in);
    if (in.kind == "braking") {
        return "Braking from " + formatFixed(3.6 * number(in, {"braking", "speed_at_brake_mps"}), 1) + " km/h" + with +
               ": stops after " + formatFixed(number(in, {"braking", "stopping_distance_m"}), 2) + " m, at " +
               formatFixed(number(in, {"braking", "stop_time_s"}), 3) + " s, mean deceleration " +
               formatFixed(number(in, {"braking", "mean_deceleration_mps2"}), 2) + " m/s², peak " +
               formatFixed(number(in, {"braking", "peak_deceleration_mps2"}), 2) + " m/s²; " + hubs + ".";
    }
    if (in.kind == "lift_cycle") {
        const double start = number(in, {"lift", "start_lift_m"}), highest = number(in, {"lift", "max_lift_m"});
        // A lift above its start by less than a millimetre is a lowering (its bounce aside).
        const std::string rise = highest > start + 1e-3 ? " up to " + formatFixed(highest, 3) + " m" : "";
        return "Lift cycle" + with + ": the carriage from " + formatFixed(start, 3) + " m" + rise +
               " (lifting at up to " + formatFixed(number(in, {"lift", "max_lift_speed_mps"}), 3) +
               " m/s, lowering at up to " +
               formatFixed(number(in, {"lift", "max_lowering_speed_mps"}), 3) + " m/s), ending at " +
               formatFixed(number(in, {"lift", "end_lift_m"}), 3) + " m; lift pressure " +
               formatFixed(1e-6 * number(in, {"lift", "start_pressure_Pa"}), 2) + " MPa at rest, peak " +
               formatFixed(1e-6 * number(in, {"lift", "peak_pressure_Pa"}), 2) + " MPa; end stops up to " +
               formatFixed(1e-3 * number(in, {"lift", "peak_stop_force_N"}), 1) + " kN; " + hubs + ".";
    }
    return "Bump crossing" + with + ": pk1 " + formatFixed(number(in, {"features", "pk1_mps2"}), 2) + " m/s², pk2 " +
           formatFixed(number(in, {"features", "pk2_mps2"}), 2) + " m/s²; " + hubs + ".";
}

}  // namespace forkbench
