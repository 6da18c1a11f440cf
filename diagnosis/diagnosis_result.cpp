#include "diagnosis/diagnosis_result.h"
#include "diagnosis/diagnosis_settings.h"
#include "bench/extensions/model_extension.h"
#include "common/file_output.h"
#include "common/output_folder.h"
#include "common/number_format.h"

#include <cmath>
#include <filesystem>

namespace forkbench {

namespace fs = std::filesystem;

namespace {

/// "40-80 Hz, 80-160 Hz, 160-400 Hz" (or "40 Hz and above" with no top): the high bands
/// whose envelopes the residual compares.
std::string highBandsText(const BandSplitSettings& split) {
    const std::vector<double> edges = highBandEdges(split);
    std::string text;
    for (std::size_t b = 0; b < edges.size(); ++b) {
        const bool top = b + 1 == edges.size();
        text += (b ? ", " : "") + numberText(edges[b]);
        if (!top) text += "-" + numberText(edges[b + 1]) + " Hz";
        else text += split.top_hz > 0 ? "-" + numberText(split.top_hz) + " Hz" : " Hz and above";
    }
    return text;
}

nlohmann::json targetsJson(const SignalFeatures* measured, const SimulationOutcome& o) {
    nlohmann::json t = nlohmann::json::object();
    auto entry = [](double m, double s) {
        return nlohmann::json{{"measured", m}, {"model", s}, {"error_pct", 100.0 * (s - m) / m}};
    };
    if (!measured) return t;
    t["pk1"] = entry(measured->pk1.value_mps2, o.pk1.value_mps2);
    t["pk2"] = entry(measured->pk2.value_mps2, o.pk2.value_mps2);
    if (std::isfinite(o.pitchModal_hz) && measured->pitch.pitch_hz > 0)
        t["pitch_hz"] = entry(measured->pitch.pitch_hz, o.pitchModal_hz);
    return t;
}

nlohmann::json symptomsJson(const std::vector<Symptom>& s) {
    nlohmann::json a = nlohmann::json::array();
    for (const Symptom& x : s) a.push_back({{"name", x.name}, {"channel", x.channel}, {"value", x.value}, {"unit", x.unit}});
    return a;
}

nlohmann::json parametersJson(const Assessment& a) {
    nlohmann::json p = nlohmann::json::object();
    for (std::size_t i = 0; i < a.fit.physical.size(); ++i) p[a.model->parameters()[i].name] = a.fit.physical[i];
    return p;
}

nlohmann::json alignmentJson(const DiagnosisData& d) {
    nlohmann::json front = nlohmann::json::array(), rear = nlohmann::json::array();
    for (const RunOffsets& o : d.runOffsets) {
        front.push_back(1e3 * o.front_s);
        rear.push_back(1e3 * o.rear_s);
    }
    return {{"method", "each run shifted onto the average of all runs by cross-correlation on the front and the rear "
                       "impact window (offsets centred, sub-sample); fit and held-out averages are made of the shifted runs"},
            {"front_offset_ms", front},
            {"rear_offset_ms", rear}};
}

nlohmann::json calibrationJson(const DiagnosisResult& r, const Assessment& a) {
    nlohmann::json params = nlohmann::json::array();
    for (std::size_t i = 0; i < a.fit.physical.size(); ++i) {
        const DiagnosisParameter& p = a.model->parameters()[i];
        params.push_back({{"name", p.name},
                          {"initial", p.initial},
                          {"calibrated", a.fit.physical[i]},
                          {"lower", p.lower},
                          {"upper", p.upper},
                          {"scale", p.logScale ? "log" : "linear"},
                          {"added", p.extension}});
    }
    const BandSplitSettings& split = r.data.split;
    return nlohmann::json{{"model", a.id.empty() ? "base" : a.id},
                          {"algorithm", "cobyla"},
                          {"objective", "mean square band-split residual of every channel against the odd runs (below " +
                                            numberText(split.split_hz) + " Hz: sample by sample against their aligned "
                                            "average; in each band of " + highBandsText(split) +
                                            ": the envelope of their mean band power, noise floor removed)"},
                          {"evaluations", a.fit.evaluations},
                          {"failed_evaluations", a.fit.failed},
                          {"status", a.fit.status},
                          {"parameters", params},
                          {"fit_residual_rms_mps2", std::sqrt(a.fit.fitMeanSquare)},
                          {"heldout_residual_rms_mps2", std::sqrt(a.heldoutMs)},
                          {"targets", targetsJson(r.measured, a.outcome)}};
}

/// The vehicle file with the model's base values and its extension, if any.
nlohmann::json modelVehicle(const DiagnosisResult& r, const Assessment& a) {
    nlohmann::json v = r.vehicleJson;
    const ParameterMap& map = a.model->baseMap();  // a control's holds its pool terms too
    const auto baseEnd = a.fit.physical.begin() + static_cast<long>(map.size());
    map.applyToJson(v, std::vector<double>(a.fit.physical.begin(), baseEnd));
    if (!a.id.empty()) {
        nlohmann::json e = {{"id", a.id}};
        for (const auto& [key, value] : a.model->setting(a.fit.physical).values) e[key] = value;
        if (!v.contains("extensions")) v["extensions"] = nlohmann::json::array();
        v["extensions"].push_back(e);
    }
    return v;
}

nlohmann::json signatureJson(const Assessment& a) {
    if (!a.signature) return nullptr;
    const ResolvedSignature& s = *a.signature;
    nlohmann::json spans = nlohmann::json::array();
    return {{"channels", s.channels},
            {"band_hz", {s.declared.low_hz, s.declared.high_hz}},
            {"compared_band", s.bandText},
            {"window_s", s.windowSeconds},
            {"effect_parameters", s.declared.effectParameters},
            {"why", s.declared.why},
            {"heldout_base_rms_mps2", a.checks.signature.baseRms},
            {"heldout_rms_mps2", a.checks.signature.candidateRms},
            {"heldout_gain_pct", a.checks.signature.gain_pct},
            {"fell", a.checks.signature.fell()}};
}

nlohmann::json absorbingJson(const Assessment& a) {
    nlohmann::json out = nlohmann::json::array();
    for (const AbsorbingFinding& f : a.checks.absorbing)
        out.push_back({{"parameter", f.parameter},
                       {"value", f.value},
                       {"neutral", f.neutral},
                       {"bound", f.bound},
                       {"distance_fraction", f.distanceFraction}});
    return out;
}

nlohmann::json controlCheckJson(const Assessment& a) {
    const ControlCheck& c = a.checks.control;
    if (!c.available) return nullptr;
    return {{"id", c.id}, {"heldout_residual_rms_mps2", c.controlHeldoutRms}, {"beaten", c.beaten}};
}

nlohmann::json candidateJson(const Assessment& a) {
    return {{"id", a.id},
            {"signature", signatureJson(a)},
            {"absorbing", absorbingJson(a)},
            {"control", controlCheckJson(a)},
            {"physical", a.checks.pass()},
            {"rejected_because", a.checks.reasons()},
            {"heldout_residual_gain_pct", a.gain_pct},
            {"criterion_name", "BIC"},
            {"criterion", a.criterion},
            {"parameters", parametersJson(a)},
            {"added_parameters", a.model->addedParameterCount()},
            {"heldout_residual_rms_mps2", std::sqrt(a.heldoutMs)},
            {"fit_residual_rms_mps2", std::sqrt(a.fit.fitMeanSquare)},
            {"heldout_run_gain_pct", {{"mean", a.runs.gain_pct.mean}, {"standard_error", a.runs.gain_pct.standardError}}},
            {"heldout_run_ms_reduction_mps2_sq",
             {{"mean", a.runs.reduction.mean}, {"standard_error", a.runs.reduction.standardError}, {"t", a.runs.t}}},
            {"significant", a.significant},
            {"evaluations", a.fit.evaluations},
            {"description", findExtension(a.id).description()}};
}

/// The method: data split, window, residual, criterion and verdict rule with its numbers.
nlohmann::json heldoutJson(const DiagnosisResult& r) {
    const DiagnosisData& data = r.data;
    const BandSplitSettings& split = data.split;
    return {{"fit", "average of the odd runs (" + std::to_string(data.fitRunCount) + ")"},
            {"heldout", "average of the even runs (" + std::to_string(data.heldoutRuns.size()) + ") and each even run"},
            {"window_s", {data.average.time_s[data.begin], data.average.time_s[data.end - 1]}},
            {"channels", data.channels},
            {"effective_sample_count", r.nEff},
            {"integrator_accuracy", r.integratorAccuracy},
            {"run_alignment", alignmentJson(data)},
            {"residual", "band-split: below " + numberText(split.split_hz) +
                             " Hz sample by sample against the runs' average, in each band of " + highBandsText(split) +
                             " the RMS envelope of the runs' mean band power (" + numberText(1e3 * split.smoothing_s) +
                             " ms smoothing, noise floor of [" + numberText(split.quietBegin_s) + ", " +
                             numberText(split.quietEnd_s) + "] s removed); a single run or model as one run"},
            {"criterion", "BIC = N ln(mean square held-out residual) + k ln(N)"},
            {"verdict_rule", "lowest BIC below the base model's among the candidates with held-out gain >= "
                             "minimum_gain_pct, the mean over the held-out runs of the reduction of each run's mean "
                             "square residual > t_critical standard errors (paired, one-sided Student t at false_alarm / "
                             "candidates, Bonferroni), a held-out residual inside the candidate's signature below the "
                             "base model's, no effect parameter within absorbing_fraction of its range of the bound "
                             "opposite its neutral value, and a held-out residual below its control's"},
            {"absorbing_fraction", kAbsorbingFraction},
            {"minimum_gain_pct", kDiagnosisSettings.minimumGain_pct},
            {"false_alarm", kDiagnosisSettings.falseAlarm},
            {"t_critical", r.tCritical},
            {"candidate_step_budget", r.stepBudget},
            {"fast", r.fast}};
}

/// signature.csv: the level inside the shown candidate's signature band over the compared
/// window, and whether each sample lies in its windows; the plot's description for
/// diagnosis.json (null without a candidate).
nlohmann::json writeSignatureSeries(const fs::path& out, const DiagnosisResult& r) {
    if (!r.shown || !r.shown->signature) return nullptr;
    const ResolvedSignature& sig = *r.shown->signature;
    const DiagnosisData& d = r.data;
    TimeHistory h;
    h.time_s.assign(d.average.time_s.begin() + static_cast<long>(d.begin), d.average.time_s.begin() + static_cast<long>(d.end));
    h.add("measured_heldout", "m/s^2").values = signatureLevel(d, sig, d.heldoutBands);
    h.add("base", "m/s^2").values = signatureLevel(d, sig, r.base.bands);
    h.add("extended", "m/s^2").values = signatureLevel(d, sig, r.shown->bands);
    Channel& inside = h.add("in_signature", "");
    inside.values.assign(h.time_s.size(), 0.0);
    for (const auto& [a, b] : sig.spans)
        for (std::size_t k = a; k < b; ++k) inside.values[k - d.begin] = 1.0;
    writeTimeHistoryCsv((out / "signature.csv").string(), h);
    return {{"file", "signature.csv"},
            {"model", r.shown->id},
            {"named", r.shown == r.verdict},
            {"band", sig.bandText},
            {"channels", sig.channels}};
}

}  // namespace

void removeDiagnosisResults(const std::string& outFolder, bool resume) {
    removeEarlierResults(outFolder, {"diagnosis.json", "vehicle.extended.json", "timing.json", "signature.csv"});
    // A resumed run reads the per-model histories back.
    if (!resume) removeEarlierResults(outFolder, {"baseline", "candidates", "controls"});
}

DiagnosisTotals writeDiagnosisResults(const std::string& outFolder, const DiagnosisResult& r, const Stopwatch& clock) {
    const fs::path out(outFolder);
    const Assessment& base = r.base;
    writeJsonFile((out / "baseline" / "calibration.json").string(), calibrationJson(r, base));
    writeJsonFile((out / "baseline" / "vehicle.calibrated.json").string(), modelVehicle(r, base));
    nlohmann::json candidates = nlohmann::json::array();
    int evaluations = base.fit.evaluations;
    // What --resume read back from history.csv rather than simulated again.
    int simulated = base.fit.simulated, reused = base.fit.reused;
    long steps = base.fit.steps;
    nlohmann::json timingModels = {{"base", base.wall_s}};
    auto count = [&](const Assessment& a) {
        evaluations += a.fit.evaluations;
        simulated += a.fit.simulated;
        reused += a.fit.reused;
        steps += a.fit.steps;
        timingModels[a.id] = a.wall_s;
    };
    for (const Assessment& a : r.candidates) {
        const fs::path folder = out / "candidates" / a.id;
        writeJsonFile((folder / "calibration.json").string(), calibrationJson(r, a));
        writeJsonFile((folder / "vehicle.calibrated.json").string(), modelVehicle(r, a));
        candidates.push_back(candidateJson(a));
        count(a);
    }
    nlohmann::json controls = nlohmann::json::array();
    for (const Assessment& a : r.controls) {
        const fs::path folder = out / "controls" / a.id;
        writeJsonFile((folder / "calibration.json").string(), calibrationJson(r, a));
        nlohmann::json terms = nlohmann::json::array();
        for (const DiagnosisParameter& p : a.model->parameters())
            if (p.extension) terms.push_back(p.name);
        controls.push_back({{"id", a.id},
                            {"free_terms", terms},
                            {"added_parameters", a.model->addedParameterCount()},
                            {"parameters", parametersJson(a)},
                            {"heldout_residual_rms_mps2", std::sqrt(a.heldoutMs)},
                            {"heldout_residual_gain_pct", a.gain_pct},
                            {"criterion", a.criterion},
                            {"evaluations", a.fit.evaluations}});
        count(a);
    }
    nlohmann::json ranking = nlohmann::json::array();
    for (const PoolSensitivity& p : r.poolRanking)
        ranking.push_back({{"name", p.name},
                           {"probe_step", p.step},
                           {"heldout_ms_change_mps2_sq", p.heldoutMsChange},
                           {"ok", p.ok},
                           {"failure", p.failure}});
    const Assessment& chosen = r.verdict ? *r.verdict : base;
    const std::string cause = r.verdict ? r.verdict->id : std::string("none");
    nlohmann::json diagnosis = {
        {"verdict",
         {{"cause", cause},
          {"evidence", r.evidence},
          {"heldout_gain_pct", r.verdict ? r.verdict->gain_pct : 0.0},
          {"signature_gain_pct", r.verdict ? nlohmann::json(r.verdict->checks.signature.gain_pct) : nlohmann::json(nullptr)},
          {"signature_gain_target_pct", kSignatureGainTarget_pct},
          {"signature_gain_target_met",
           r.verdict ? nlohmann::json(r.verdict->checks.signature.gain_pct >= kSignatureGainTarget_pct)
                     : nlohmann::json(nullptr)}}},
        {"symptoms", symptomsJson(r.symptoms)},
        {"base_vehicle", r.baseVehicle},
        {"signature_plot", writeSignatureSeries(out, r)},
        {"candidates", candidates},
        {"controls",
         {{"rule", "per number k of added parameters among the contenders (candidates passing every other test), "
                   "the base model with the k pool terms "
                   "whose quarter-unit probe from the base fit changes the held-out mean square residual most, "
                   "fitted and held out like a candidate"},
          {"pool_ranking", ranking},
          {"models", controls}}},
        {"baseline",
         {{"heldout_residual_rms_mps2", std::sqrt(base.heldoutMs)},
          {"fit_residual_rms_mps2", std::sqrt(base.fit.fitMeanSquare)},
          {"criterion", base.criterion},
          {"parameters", parametersJson(base)},
          {"targets", targetsJson(r.measured, base.outcome)}}},
        {"extended",
         {{"id", cause},
          {"heldout_residual_rms_mps2", std::sqrt(chosen.heldoutMs)},
          {"criterion", chosen.criterion},
          {"parameters", parametersJson(chosen)},
          {"targets", targetsJson(r.measured, chosen.outcome)}}},
        {"heldout", heldoutJson(r)}};
    writeJsonFile((out / "vehicle.extended.json").string(), modelVehicle(r, chosen));
    DiagnosisTotals totals;
    totals.evaluations = evaluations;
    totals.wall_s = clock.elapsed_s();
    writeJsonFile((out / "timing.json").string(),
                  {{"wall_time_s", totals.wall_s}, {"steps", steps}, {"evaluations", evaluations},
                   {"simulated", simulated}, {"reused_from_history", reused}, {"models_wall_time_s", timingModels}});
    writeJsonFile((out / "diagnosis.json").string(), diagnosis);
    return totals;
}

}  // namespace forkbench
