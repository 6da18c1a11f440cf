#include "calibration/heldout_record.h"

#include "common/number_format.h"

#include <cmath>

namespace forkbench {

namespace {

nlohmann::json finiteOrNull(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

nlohmann::json featuresJson(const RecordFeatures& f) {
    return {{"pk1_mps2", f.pk1_mps2},
            {"pk2_mps2", f.pk2_mps2},
            {"lines_found", f.linesFound},
            {"pitch_hz", f.linesFound ? nlohmann::json(f.pitch_hz) : nlohmann::json(nullptr)},
            {"bounce_hz", f.linesFound ? nlohmann::json(f.bounce_hz) : nlohmann::json(nullptr)},
            {"pitch_above_bounce", f.linesFound ? nlohmann::json(f.pitchAboveBounce()) : nlohmann::json(nullptr)},
            {"lines_error", f.linesError}};
}

nlohmann::json comparisonJson(const RecordComparison& c) {
    return {{"relative_mean_square", c.relativeMeanSquare},
            {"high_band_relative_mean_square",
             c.highBandRelativeRms.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.highBandRelativeMeanSquare)},
            {"features", featuresJson(c.features)},
            {"pk1_error_pct", c.pk1Error_pct},
            {"pk2_error_pct", c.pk2Error_pct},
            {"pitch_error_pct", finiteOrNull(c.pitchError_pct)},
            {"bounce_error_pct", finiteOrNull(c.bounceError_pct)},
            {"pattern_matches", c.patternMatches}};
}

}  // namespace

HeldoutRecordCheck checkHeldoutRecord(const RecordTargets& t, const RecordObjectiveSpec& spec,
                                      const TimeHistory& initial, const RecordFeatures& fi,
                                      const TimeHistory& calibrated, const RecordFeatures& fc) {
    HeldoutRecordCheck c;
    c.fitInitial = compareRecord(t, spec, initial, fi, false);
    c.fitCalibrated = compareRecord(t, spec, calibrated, fc, false);
    c.heldoutInitial = compareRecord(t, spec, initial, fi, true);
    c.heldoutCalibrated = compareRecord(t, spec, calibrated, fc, true);
    const double before = std::sqrt(c.heldoutInitial.relativeMeanSquare);
    const double after = std::sqrt(c.heldoutCalibrated.relativeMeanSquare);
    std::string worseChannels;
    for (std::size_t k = 0; k < t.channels.size(); ++k)
        if (c.heldoutCalibrated.rms_mps2[k] > c.heldoutInitial.rms_mps2[k])
            worseChannels += std::string(worseChannels.empty() ? "" : ", ") + t.channels[k] + " " +
                             formatSignificant(c.heldoutInitial.rms_mps2[k], 3) + " -> " +
                             formatSignificant(c.heldoutCalibrated.rms_mps2[k], 3) + " m/s^2";
    // The high band (the impacts' ringing), where the objective has it.
    std::string highBand;
    bool highBandWorse = false;
    if (!c.heldoutInitial.highBandRelativeRms.empty()) {
        const double hbBefore = std::sqrt(c.heldoutInitial.highBandRelativeMeanSquare);
        const double hbAfter = std::sqrt(c.heldoutCalibrated.highBandRelativeMeanSquare);
        highBandWorse = hbAfter > hbBefore;
        highBand = std::string("; high band ") + (highBandWorse ? "WORSE " : "") + formatSignificant(hbBefore, 3) +
                   " -> " + formatSignificant(hbAfter, 3);
        // A channel whose ringing got worse is named like one whose record did.
        for (std::size_t k = 0; k < t.highBand.channels.size(); ++k)
            if (c.heldoutCalibrated.highBandRelativeRms[k] > c.heldoutInitial.highBandRelativeRms[k])
                worseChannels += std::string(worseChannels.empty() ? "" : ", ") + t.highBand.channels[k] +
                                 " high band " + formatSignificant(c.heldoutInitial.highBandRelativeRms[k], 3) + " -> " +
                                 formatSignificant(c.heldoutCalibrated.highBandRelativeRms[k], 3);
    }
    // Worse overall, on any channel, in the high band or in any channel's high band: a
    // durability engineer reads every channel, and the peaks and the loads' high-cycle
    // content follow the high band.
    c.worse = after > before || !worseChannels.empty() || highBandWorse;
    c.verdict = std::string(c.worse ? "WORSE on held-out data" : "better on held-out data") +
                ": relative RMS residual of the even runs' record " + formatSignificant(before, 3) + " -> " +
                formatSignificant(after, 3) + " (" + formatSignificant(100.0 * (after / before - 1.0), 3) + " %)" +
                highBand + (worseChannels.empty() ? "" : "; worse on " + worseChannels);
    return c;
}

nlohmann::json heldoutRecordJson(const HeldoutRecordCheck& c, const RecordTargets& t, const RecordObjectiveSpec& spec) {
    nlohmann::json channels = nlohmann::json::array();
    for (std::size_t k = 0; k < t.channels.size(); ++k) {
        auto half = [&](const RecordComparison& a, const RecordComparison& b, double measuredRms) {
            nlohmann::json row{{"measured_rms_mps2", measuredRms},
                               {"rms_initial_mps2", a.rms_mps2[k]},
                               {"rms_calibrated_mps2", b.rms_mps2[k]},
                               {"correlation_initial", a.correlation[k]},
                               {"correlation_calibrated", b.correlation[k]}};
            if (!a.highBandRelativeRms.empty()) {  // the record channels lead the high band's list
                row["high_band_relative_rms_initial"] = a.highBandRelativeRms[k];
                row["high_band_relative_rms_calibrated"] = b.highBandRelativeRms[k];
            }
            return row;
        };
        channels.push_back({{"channel", t.channels[k]},
                            {"fit", half(c.fitInitial, c.fitCalibrated, t.fitRms[k])},
                            {"heldout", half(c.heldoutInitial, c.heldoutCalibrated, t.heldoutRms[k])}});
    }
    nlohmann::json highBand = nlohmann::json::array();
    for (std::size_t k = 0; k < t.highBand.channels.size(); ++k) {
        auto half = [&](const RecordComparison& a, const RecordComparison& b, double measuredRms) {
            return nlohmann::json{{"measured_envelope_rms_mps2", measuredRms},
                                  {"relative_rms_initial", a.highBandRelativeRms[k]},
                                  {"relative_rms_calibrated", b.highBandRelativeRms[k]}};
        };
        highBand.push_back({{"channel", t.highBand.channels[k]},
                            {"fit", half(c.fitInitial, c.fitCalibrated, t.highBand.fitRms[k])},
                            {"heldout", half(c.heldoutInitial, c.heldoutCalibrated, t.highBand.heldoutRms[k])}});
    }
    return {{"description", "the channels low-passed at " + formatSignificant(spec.lowpass_hz, 3) +
                                " Hz (zero-phase Butterworth, single-pass order " + std::to_string(spec.lowpassOrder) +
                                ") on [t_f + " + formatSignificant(spec.beginAfterFrontImpact_s, 3) + ", t_r + " +
                                formatSignificant(spec.endAfterRearImpact_s, 3) +
                                "] s; fit: the odd runs' average, heldout: the even runs'" +
                                (t.highBand.samples.empty()
                                     ? std::string()
                                     : "; high band: the energy envelopes of the octaves from " +
                                           formatSignificant(t.highBand.split.split_hz, 3) + " Hz to the rig's " +
                                           formatSignificant(t.highBand.split.top_hz, 3) +
                                           " Hz, RMS error over the measured envelope RMS")},
            {"window_s", {t.window_begin_s, t.window_end_s}},
            {"fit_runs", t.fitRuns},
            {"heldout_runs", t.heldoutRuns},
            {"channels", channels},
            {"high_band_channels", highBand},
            {"measured", {{"fit", featuresJson(t.fitFeatures)}, {"heldout", featuresJson(t.heldoutFeatures)}}},
            {"fit", {{"initial", comparisonJson(c.fitInitial)}, {"calibrated", comparisonJson(c.fitCalibrated)}}},
            {"heldout",
             {{"initial", comparisonJson(c.heldoutInitial)}, {"calibrated", comparisonJson(c.heldoutCalibrated)}}},
            {"heldout_worse", c.worse},
            {"verdict", c.verdict}};
}

}  // namespace forkbench
