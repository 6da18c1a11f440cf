#include "reports/report_analysis.h"

#include "common/errors.h"
#include "reports/pdf_plot.h"

#include <cctype>
#include <cmath>
#include <limits>
#include <sstream>

namespace forkbench {

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

double errorPct(double simulated, double measured) {
    return std::isfinite(simulated) && std::isfinite(measured) && measured != 0
               ? 100.0 * (simulated - measured) / measured
               : kNaN;
}

double toleranceFromCalibration(const ReportInputs& in, const std::string& target, double fallback) {
    if (!in.calibration) return fallback;
    const double t = findSummaryNumber(*in.calibration, {"targets", target, "tolerance_pct"});
    return std::isfinite(t) ? t : fallback;
}

/// "a", "a and b", "a, b and c".
std::string joinWords(const std::vector<std::string>& words) {
    std::string out;
    for (std::size_t k = 0; k < words.size(); ++k)
        out += (k == 0 ? "" : (k + 1 == words.size() ? " and " : ", ")) + words[k];
    return out;
}

std::string describeErrors(const std::vector<FeatureComparison>& rows, bool calibrated) {
    std::vector<std::string> parts;
    for (const auto& r : rows)
        parts.push_back(r.name + " " + plot::formatPercent(calibrated ? r.calibratedError_pct() : r.initialError_pct()));
    std::string out;
    for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
    return out;
}

std::vector<std::string> listFailures(const std::vector<FeatureComparison>& rows, bool calibrated) {
    std::vector<std::string> out;
    for (const auto& r : rows)
        if (!(calibrated ? r.calibratedPasses() : r.initialPasses())) out.push_back(r.name);
    return out;
}

/// The held-out half of calibration.json's record section: sqrt of its relative mean square.
double heldoutRelativeRms(const nlohmann::json& cal, const char* model) {
    const double ms = findSummaryNumber(cal, {"record", "heldout", model, "relative_mean_square"});
    return ms >= 0 ? std::sqrt(ms) : kNaN;
}

/// "; the calibrated model is worse on held-out data (relative RMS residual 0.41 → 0.52)":
/// a fit that is better on paper and worse in fact must not read as a success.
std::string describeHeldout(const HeldoutJudgement& h) {
    std::string out = std::string("; the calibrated model is ") + (h.worse ? "worse" : "better") + " on held-out data";
    if (std::isfinite(h.before) && std::isfinite(h.after))
        out += " (relative RMS residual " + plot::formatSignificant(h.before, 3) + " → " +
               plot::formatSignificant(h.after, 3) + ")";
    return out;
}

std::string makeVerdict(const ReportInputs& in, const ReportAnalysis& a) {
    std::ostringstream s;
    if (in.diagnosis) {
        const nlohmann::json& d = *in.diagnosis;
        std::string cause = "none";
        if (d.contains("verdict") && d["verdict"].is_object() && d["verdict"].contains("cause") &&
            d["verdict"]["cause"].is_string())
            cause = d["verdict"]["cause"].get<std::string>();
        const double base = findSummaryNumber(d, {"baseline", "heldout_residual_rms_mps2"});
        const double ext = findSummaryNumber(d, {"extended", "heldout_residual_rms_mps2"});
        double gain = kNaN;
        if (d.contains("candidates") && d["candidates"].is_array())
            for (const auto& c : d["candidates"])
                if (c.value("id", std::string()) == cause && c.contains("heldout_residual_gain_pct") &&
                    c["heldout_residual_gain_pct"].is_number())
                    gain = c["heldout_residual_gain_pct"].get<double>();
        if (cause == "none") {
            s << "Diagnosis: no model extension earns its parameters on held-out data (cause none); ";
        } else {
            s << "Diagnosis names " << cause << " as the cause: held-out residual " << plot::formatFixed(base, 2)
              << " → " << plot::formatFixed(ext, 2) << " m/s² (gain " << plot::formatFixed(gain, 1) << " %); ";
        }
    }
    const bool calibrated = in.calibration && std::isfinite(a.features[0].calibrated);
    const std::vector<std::string> failures = listFailures(a.features, calibrated);
    s << (calibrated ? "the updated model" : "the model before updating") << " against the measured average: "
      << describeErrors(a.features, calibrated);
    if (failures.empty())
        s << ", all within the tolerances";
    else
        s << ", outside the tolerance on " << joinWords(failures);
    s << " (pk1 ±" << plot::formatFixed(a.features[0].tolerance_pct, 0) << " %, pk2 ±"
      << plot::formatFixed(a.features[1].tolerance_pct, 0) << " %, pitch ±"
      << plot::formatFixed(a.features[2].tolerance_pct, 0) << " %)";
    if (a.heldout) s << describeHeldout(*a.heldout);
    std::vector<std::string> missing;
    if (!in.calibration) missing.push_back("calibration");

    if (!in.diagnosis) missing.push_back("diagnosis");
    if (!missing.empty()) s << "; " << joinWords(missing) << " not run";
    s << ".";
    std::string text = s.str();
    text[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(text[0])));
    return text;
}

}  // namespace

std::optional<HeldoutJudgement> readHeldoutJudgement(const nlohmann::json& cal) {
    const nlohmann::json none;
    const nlohmann::json& record = cal.contains("record") && cal["record"].is_object() ? cal["record"] : none;
    // The top-level fields first: the record section is the detail they summarise.
    const nlohmann::json* source = cal.contains("heldout_worse") && cal["heldout_worse"].is_boolean() ? &cal
                                   : record.contains("heldout_worse") && record["heldout_worse"].is_boolean()
                                       ? &record
                                       : nullptr;
    if (!source) return std::nullopt;
    HeldoutJudgement h;
    h.worse = (*source)["heldout_worse"].get<bool>();
    if (source->contains("verdict") && (*source)["verdict"].is_string()) h.verdict = (*source)["verdict"].get<std::string>();
    if (h.verdict.empty()) h.verdict = h.worse ? "WORSE on held-out data" : "better on held-out data";
    h.before = heldoutRelativeRms(cal, "initial");
    h.after = heldoutRelativeRms(cal, "calibrated");
    return h;
}

double FeatureComparison::initialError_pct() const { return errorPct(initial, measured); }
double FeatureComparison::calibratedError_pct() const { return errorPct(calibrated, measured); }
bool FeatureComparison::initialPasses() const { return std::abs(initialError_pct()) <= tolerance_pct; }
bool FeatureComparison::calibratedPasses() const { return std::abs(calibratedError_pct()) <= tolerance_pct; }

ReportFeatures calcReportFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m) {
    ReportFeatures f;
    try {
        const SignalFeatures s = extractFeatures(history, test, wheelbase_m);
        f.windows = s.windows;
        f.pk1 = s.pk1;
        f.pk2 = s.pk2;
        f.freeFall = s.freeFall;
        f.pitch = s.pitch;
    } catch (const ComputationError& e) {
        // Only the pitch identification throws ComputationError; the other features stand.
        const PeakFeatures p = extractPeakFeatures(history, test, wheelbase_m, featureDefinitionFor(test));
        f.windows = p.windows;
        f.pk1 = p.pk1;
        f.pk2 = p.pk2;
        f.freeFall = p.freeFall;
        f.pitchError = e.what();
    }
    return f;
}

ReportAnalysis analyseReport(const ReportInputs& in) {
    ReportAnalysis a;
    const double wheelbase = in.vehicle.wheelbase_m();
    a.measured = calcReportFeatures(in.dataset.average, in.dataset.test, wheelbase);
    a.initial = calcReportFeatures(in.initial.channels, in.dataset.test, wheelbase);
    if (in.calibrated) a.calibrated = calcReportFeatures(in.calibrated->channels, in.dataset.test, wheelbase);

    const StudyTolerances study;
    const double measuredPitch = a.measured.pitch ? a.measured.pitch->pitch_hz : kNaN;
    // After updating: the simulation of the calibrated vehicle when the run made one, else the
    // calibrated values calibration.json reports.
    auto summary = [&](const std::optional<SimulatedRun>& run, const std::string& key, const std::string& target) {
        if (run) return findSummaryNumber(run->summary, {"features", key});
        return in.calibration ? findSummaryNumber(*in.calibration, {"targets", target, "calibrated"}) : kNaN;
    };
    // The simulated pitch is the linearised mode labelled pitch (omega_pS), as in the study
    // and calibration.json.
    // The simulated values are those the simulate step recorded in summary.json (the same
    // definitions, computed before its channels were written).
    a.features.push_back({"pk1", "m/s^2", a.measured.pk1.value_mps2,
                          findSummaryNumber(in.initial.summary, {"features", "pk1_mps2"}),
                          summary(in.calibrated, "pk1_mps2", "pk1"), toleranceFromCalibration(in, "pk1", study.pk1_pct)});
    a.features.push_back({"pk2", "m/s^2", a.measured.pk2.value_mps2,
                          findSummaryNumber(in.initial.summary, {"features", "pk2_mps2"}),
                          summary(in.calibrated, "pk2_mps2", "pk2"), toleranceFromCalibration(in, "pk2", study.pk2_pct)});
    a.features.push_back({"pitch", "Hz", measuredPitch, findSummaryNumber(in.initial.summary, {"features", "pitch_hz"}),
                          summary(in.calibrated, "pitch_hz", "pitch_hz"),
                          toleranceFromCalibration(in, "pitch_hz", study.pitch_pct)});
    if (in.calibration) a.heldout = readHeldoutJudgement(*in.calibration);
    a.verdict = makeVerdict(in, a);
    return a;
}

}  // namespace forkbench
