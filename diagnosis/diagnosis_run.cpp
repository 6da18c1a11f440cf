#include "calibration/run_limits.h"
#include "diagnosis/diagnosis_run.h"
#include "bench/vehicle_file.h"
#include "bench/extensions/model_extension.h"
#include "diagnosis/diagnosis_base_parameters.h"
#include "diagnosis/diagnosis_candidate.h"
#include "diagnosis/diagnosis_data.h"
#include "diagnosis/diagnosis_symptoms.h"
#include "diagnosis/heldout_comparison.h"
#include "measurement/simulation.h"
#include "common/errors.h"
#include "common/file_output.h"

#include <boost/math/distributions/students_t.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace forkbench {

namespace fs = std::filesystem;

namespace {

constexpr double kFastRecord_s = 2.6;
constexpr double kWindowEndAfterRear_s = 0.8;
/// The smallest held-out gain named as a cause [% of the base model's residual RMS]. The
/// per-run standard error only measures the runs' noise (they share the truck's systematic
/// error), so a tiny gain can be "significant" and still explain nothing an engineer would
/// act on: such a candidate is reported with its numbers, not named.
constexpr double kMinimumGain_pct = 3.0;
/// The family-wise false-alarm rate of the per-run test: every candidate is one more
/// chance to find a gain in noise, so each is tested at kFalseAlarm / (candidates), one
/// sided, with Student's t on the held-out runs (Bonferroni).
constexpr double kFalseAlarm = 0.05;
/// The integrator accuracy of every simulation of the diagnosis (the vehicle file's, if
/// finer). The fits compare records in their high band, where a variable-step integrator's
/// step sequence shows: at 1e-4, changing a contact stiffness by 4e-10 of itself changed
/// the fit residual by 2.6 %, as much as the effects to be found, so the optimisers chased
/// that noise and the per-run test drowned in it. At 1e-5 the same scatter is 0.5 %, for
/// about 15 % more steps. Calibrate and simulate keep the file's accuracy.
constexpr double kEvaluationAccuracy = 1e-5;
/// A candidate's evaluation may take this many times the integrator steps of the base
/// model's costliest one before it fails: play and stops legitimately cost a few times
/// more, a model chattering at a stop hundreds of times more (it held a run up for minutes).
constexpr long kStepBudgetFactor = 10;

struct Assessment {
    std::string id;  ///< "" for the base model
    std::unique_ptr<CandidateModel> model;
    CandidateFit fit;
    SimulationOutcome outcome;     ///< the best point on the whole record, modes included
    double heldoutMs = 0;          ///< on the even runs' average
    std::vector<double> runMs;     ///< per held-out run
    std::vector<double> heldoutChannelRms;
    std::vector<Symptom> symptoms;
    int k = 0;                     ///< fitted parameters
    double criterion = 0;
    double gain_pct = 0;
    HeldoutRunComparison runs;     ///< against the base model, run by run
    bool significant = false;
    double wall_s = 0;
};

std::string fmt(double x, int precision = 3) {
    std::ostringstream s;
    s.precision(precision);
    s << x;
    return s.str();
}

/// "40-80 Hz, 80-160 Hz, 160-400 Hz" (or "40 Hz and above" with no top): the high bands
/// whose envelopes the residual compares.
std::string highBandsText(const BandSplitSettings& split) {
    const std::vector<double> edges = highBandEdges(split);
    std::string text;
    for (std::size_t b = 0; b < edges.size(); ++b) {
        const bool top = b + 1 == edges.size();
        text += (b ? ", " : "") + fmt(edges[b]);
        if (!top) text += "-" + fmt(edges[b + 1]) + " Hz";
        else text += split.top_hz > 0 ? "-" + fmt(split.top_hz) + " Hz" : " Hz and above";
    }
    return text;
}

nlohmann::json targetsJson(const DiagnosisData& d, const SignalFeatures* measured, const SimulationOutcome& o) {
    nlohmann::json t = nlohmann::json::object();
    auto entry = [](double m, double s) {
        return nlohmann::json{{"measured", m}, {"model", s}, {"error_pct", 100.0 * (s - m) / m}};
    };
    (void)d;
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

void assess(Assessment& a, const DiagnosisData& d) {
    SimulationOptions options;
    options.computeModes = true;
    options.maxModeFrequency_hz = 80.0;
    a.outcome = simulateBumpTest(a.model->vehicle(a.fit.physical), d.test, options);
    const TimeHistory& s = a.outcome.run.channels;
    const BandSplit bands = modelBands(d, s);
    a.heldoutMs = bandResidualMeanSquare(d, bands, d.heldoutBands);
    a.heldoutChannelRms = bandResidualChannelRms(d, bands, d.heldoutBands);
    for (const BandSplit& r : d.heldoutRunBands) a.runMs.push_back(bandResidualMeanSquare(d, bands, r));
    a.symptoms = analyseResiduals(d, s, a.outcome.modes);
    a.k = static_cast<int>(a.model->parameters().size());
}

}  // namespace

DiagnosisRunSummary runDiagnosis(const DiagnosisRunOptions& o) {
    const auto start = std::chrono::steady_clock::now();
    auto say = [&](const std::string& m) {
        if (o.progress) o.progress(m);
    };
    checkRunLimits(o.jobs, o.maxEvaluations);
    if (!o.excitation.empty() && o.excitation != "contact" && o.excitation != "imposed")
        throw InputError("--excitation: \"" + o.excitation + "\" (expected contact or imposed)");

    VehicleSpec vehicle = readVehicleSpec(o.vehicleFile);
    vehicle.solver.accuracy = std::min(vehicle.solver.accuracy, kEvaluationAccuracy);  // vehicleJson keeps the file's
    nlohmann::json vehicleJson = readVehicleJsonInlined(o.vehicleFile);
    if (!o.excitation.empty()) {
        vehicle.excitation = o.excitation;
        vehicleJson["excitation"] = o.excitation;
    }
    const MeasuredDataset dataset = readMeasuredDataset(o.testFolder);
    const DiagnosisData data =
        makeDiagnosisData(dataset, vehicle.wheelbase_m(), o.fast ? kFastRecord_s : 0.0, kWindowEndAfterRear_s);
    std::optional<SignalFeatures> measuredFeatures;
    try {
        measuredFeatures = extractFeatures(data.average, data.test, vehicle.wheelbase_m());
    } catch (const ComputationError& e) {
        say(std::string("measured pitch not identified (") + e.what() + "): pitch left out of the targets");
    }

    const CalibrationSpec spec = diagnosisBaseParameters(o.fast);
    const ParameterMap map(spec, vehicle);
    const int maxEvals = o.maxEvaluations ? *o.maxEvaluations : (o.fast ? 24 : 45);

    const fs::path out(o.outFolder);
    makeDirectories(out.string());
    for (const char* stale : {"diagnosis.json", "vehicle.extended.json", "timing.json"}) {
        std::error_code ec;
        fs::remove(out / stale, ec);
    }

    auto fitOptions = [&](const fs::path& folder, const std::string& label) {
        makeDirectories(folder.string());
        CandidateFitOptions f;
        f.maxEvaluations = maxEvals;
        f.xTolerance = o.fast ? 1e-2 : 1e-3;
        f.resume = o.resume;
        f.historyFile = (folder / "history.csv").string();
        f.progress = [say, label](const std::string& m) { say(m); };
        (void)label;
        return f;
    };

    // 1. The base model.
    say("calibrating the base model (" + std::to_string(map.size()) + " parameters, fit on the " +
        std::to_string(data.fitRunCount) + " odd runs, " + std::to_string(data.heldoutRuns.size()) +
        " even runs held out)");
    Assessment base;
    base.model = std::make_unique<CandidateModel>(vehicle, map, map.initialPhysical(), "");
    {
        const auto t0 = std::chrono::steady_clock::now();
        CandidateFitOptions f = fitOptions(out / "baseline", "base");
        f.polishEvaluations = maxEvals / 2;
        base.fit = fitCandidate(*base.model, data, f);
        assess(base, data);
        base.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    const long stepBudget = kStepBudgetFactor * base.fit.maxEvaluationSteps;
    const std::vector<double> warm(base.fit.physical.begin(), base.fit.physical.begin() + static_cast<long>(map.size()));
    const double nEff = effectiveSampleCount(data, base.outcome.run.channels, data.heldoutAverage);
    base.criterion = nEff * std::log(base.heldoutMs) + base.k * std::log(nEff);
    say("base model: held-out rms " + fmt(std::sqrt(base.heldoutMs)) + " m/s^2, effective samples " + fmt(nEff));

    // 2. Candidates.
    std::vector<Assessment> cands;
    for (const auto& ext : extensionCatalogue()) {
        const std::string id = ext->id();
        if (const std::optional<std::string> why = ext->whyNotApplicable(vehicle, data.test)) {
            say("candidate " + id + " skipped: " + *why);
            continue;
        }
        bool already = false;
        for (const auto& s : vehicle.extensions) already = already || s.id == id;
        if (already) {
            say("candidate " + id + " skipped: the vehicle file has it on already");
            continue;
        }
        Assessment a;
        a.id = id;
        try {
            a.model = std::make_unique<CandidateModel>(vehicle, map, warm, id);
        } catch (const InputError& e) {
            say("candidate " + id + " skipped: " + e.what());
            continue;
        }
        cands.push_back(std::move(a));
    }
    std::atomic<std::size_t> next{0};
    std::vector<std::exception_ptr> errors(cands.size());
    std::mutex sayMutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < cands.size(); i = next++) {
            Assessment& a = cands[i];
            try {
                const auto t0 = std::chrono::steady_clock::now();
                CandidateFitOptions f = fitOptions(out / "candidates" / a.id, a.id);
                f.stepBudget = stepBudget;
                f.progress = [&](const std::string& m) {
                    std::lock_guard<std::mutex> lock(sayMutex);
                    say(m);
                };
                a.fit = fitCandidate(*a.model, data, f);
                assess(a, data);
                a.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            } catch (...) {
                errors[i] = std::current_exception();
            }
        }
    };
    {
        std::vector<std::thread> threads;
        const int n = std::max(1, std::min<int>(o.jobs, static_cast<int>(cands.size())));
        for (int t = 0; t < n; ++t) threads.emplace_back(worker);
        for (auto& t : threads) t.join();
    }
    std::vector<Assessment> done;
    for (std::size_t i = 0; i < cands.size(); ++i) {
        if (errors[i]) {
            try {
                std::rethrow_exception(errors[i]);
            } catch (const ComputationError& e) {
                say("candidate " + cands[i].id + " dropped: " + e.what());
                continue;
            }
        }
        done.push_back(std::move(cands[i]));
    }

    // 3. Held-out gain, criterion, significance.
    const double baseRms = std::sqrt(base.heldoutMs);
    const double runDof = static_cast<double>(data.heldoutRuns.size()) - 1;
    const double alpha = kFalseAlarm / static_cast<double>(std::max<std::size_t>(1, done.size()));
    const double tCritical = runDof >= 1 ? boost::math::quantile(boost::math::complement(boost::math::students_t(runDof), alpha))
                                         : INFINITY;
    for (Assessment& a : done) {
        a.criterion = nEff * std::log(a.heldoutMs) + a.k * std::log(nEff);
        a.gain_pct = 100.0 * (baseRms - std::sqrt(a.heldoutMs)) / baseRms;
        a.runs = compareHeldoutRuns(base.runMs, a.runMs);
        a.significant = a.gain_pct >= kMinimumGain_pct && a.runs.t > tCritical;
        say("candidate " + a.id + ": held-out gain " + fmt(a.gain_pct) + " %, per-run " + fmt(a.runs.gain_pct.mean) +
            " +- " + fmt(a.runs.gain_pct.standardError) + " % (mean square " + fmt(a.runs.reduction.mean) + " +- " +
            fmt(a.runs.reduction.standardError) + " lower, t = " + fmt(a.runs.t) + "), BIC " + fmt(a.criterion, 6) +
            " (base " + fmt(base.criterion, 6) + ")");
    }
    const Assessment* verdict = nullptr;
    for (const Assessment& a : done)
        if (a.criterion < base.criterion && a.significant && (!verdict || a.criterion < verdict->criterion)) verdict = &a;
    const Assessment* bestOther = nullptr;
    for (const Assessment& a : done)
        if (!bestOther || a.criterion < bestOther->criterion) bestOther = &a;

    // 4. Evidence.
    std::vector<Symptom> symptoms = base.symptoms;
    for (const Symptom& s : runScatterSymptoms(data)) symptoms.push_back(s);
    if (measuredFeatures) {
        symptoms.push_back({"pk1_error", "FL_az", base.outcome.pk1.value_mps2 - measuredFeatures->pk1.value_mps2, "m/s^2"});
        symptoms.push_back({"pk2_error", "FL_az", base.outcome.pk2.value_mps2 - measuredFeatures->pk2.value_mps2, "m/s^2"});
        if (std::isfinite(base.outcome.pitchModal_hz))
            symptoms.push_back({"pitch_error", "FL_az", base.outcome.pitchModal_hz - measuredFeatures->pitch.pitch_hz, "Hz"});
    }
    nlohmann::json evidence = nlohmann::json::array();
    const Assessment& chosen = verdict ? *verdict : base;
    if (verdict) {
        const Assessment& v = *verdict;
        evidence.push_back("held-out residual (average of the " + std::to_string(data.heldoutRuns.size()) +
                           " even runs, not fitted): " + fmt(baseRms) + " -> " + fmt(std::sqrt(v.heldoutMs)) +
                           " m/s^2 RMS, gain " + fmt(v.gain_pct) + " %");
        evidence.push_back("per held-out run gain " + fmt(v.runs.gain_pct.mean) + " +- " +
                           fmt(v.runs.gain_pct.standardError) + " % (mean +- standard error over " +
                           std::to_string(v.runMs.size()) + " runs); mean square lowered by " +
                           fmt(v.runs.reduction.mean) + " +- " + fmt(v.runs.reduction.standardError) +
                           " (m/s^2)^2, t = " + fmt(v.runs.t) + " > " + fmt(tCritical));
        evidence.push_back("BIC " + fmt(v.criterion, 6) + " vs base " + fmt(base.criterion, 6) + " with " +
                           std::to_string(v.model->addedParameterCount()) + " added parameter(s), N = " + fmt(nEff));
        // Channels the extension improves most on held-out data.
        std::vector<std::pair<double, std::size_t>> drops;
        for (std::size_t c = 0; c < data.channels.size(); ++c)
            drops.push_back({v.heldoutChannelRms[c] - base.heldoutChannelRms[c], c});
        std::sort(drops.begin(), drops.end());
        for (std::size_t i = 0; i < 3 && i < drops.size() && drops[i].first < 0; ++i) {
            const std::size_t c = drops[i].second;
            evidence.push_back("held-out " + data.channels[c] + " residual " + fmt(base.heldoutChannelRms[c]) + " -> " +
                               fmt(v.heldoutChannelRms[c]) + " m/s^2");
        }
        // Symptoms of the base model the extension removes (at least halves).
        std::vector<std::pair<double, std::size_t>> explained;
        for (std::size_t i = 0; i < base.symptoms.size() && i < v.symptoms.size(); ++i) {
            const Symptom& b = base.symptoms[i];
            const Symptom& e = v.symptoms[i];
            if (b.name != e.name || b.channel != e.channel || b.unit != e.unit || b.name == "unexplained_spectral_line")
                continue;
            if (std::abs(e.value) <= 0.5 * std::abs(b.value) && std::abs(b.value) > 0)
                explained.push_back({-(std::abs(b.value) - std::abs(e.value)), i});
        }
        std::sort(explained.begin(), explained.end());
        for (std::size_t i = 0; i < 4 && i < explained.size(); ++i) {
            const Symptom& b = base.symptoms[explained[i].second];
            const Symptom& e = v.symptoms[explained[i].second];
            evidence.push_back("explains " + b.name + " on " + b.channel + ": " + fmt(b.value) + " -> " + fmt(e.value) +
                               " " + b.unit);
        }
    } else if (bestOther) {
        evidence.push_back("no candidate earns its parameters on the held-out even runs: the best, " + bestOther->id +
                           ", gains " + fmt(bestOther->gain_pct) + " % (per run " + fmt(bestOther->runs.gain_pct.mean) +
                           " +- " + fmt(bestOther->runs.gain_pct.standardError) + " %, t = " + fmt(bestOther->runs.t) +
                           "), BIC " + fmt(bestOther->criterion, 6) +
                           " vs base " + fmt(base.criterion, 6));
    } else {
        evidence.push_back("no candidate extension could be evaluated");
    }

    // 5. Files.
    auto calibrationJson = [&](const Assessment& a) {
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
        return nlohmann::json{{"model", a.id.empty() ? "base" : a.id},
                              {"algorithm", "cobyla"},
                              {"objective", "mean square band-split residual of every channel against the odd runs (below " +
                                                fmt(data.split.split_hz) + " Hz: sample by sample against their aligned "
                                                "average; in each band of " + highBandsText(data.split) +
                                                ": the envelope of their mean band power, noise floor removed)"},
                              {"evaluations", a.fit.evaluations},
                              {"failed_evaluations", a.fit.failed},
                              {"status", a.fit.status},
                              {"parameters", params},
                              {"fit_residual_rms_mps2", std::sqrt(a.fit.fitMeanSquare)},
                              {"heldout_residual_rms_mps2", std::sqrt(a.heldoutMs)},
                              {"targets", targetsJson(data, measuredFeatures ? &*measuredFeatures : nullptr, a.outcome)}};
    };
    auto modelVehicle = [&](const Assessment& a) {
        nlohmann::json v = vehicleJson;
        map.applyToJson(v, warm.size() ? std::vector<double>(a.fit.physical.begin(),
                                                             a.fit.physical.begin() + static_cast<long>(map.size()))
                                       : warm);
        if (!a.id.empty()) {
            nlohmann::json e = {{"id", a.id}};
            for (const auto& [key, value] : a.model->setting(a.fit.physical).values) e[key] = value;
            if (!v.contains("extensions")) v["extensions"] = nlohmann::json::array();
            v["extensions"].push_back(e);
        }
        return v;
    };
    writeJsonFile((out / "baseline" / "calibration.json").string(), calibrationJson(base));
    writeJsonFile((out / "baseline" / "vehicle.calibrated.json").string(), modelVehicle(base));
    nlohmann::json candJson = nlohmann::json::array();
    int evaluations = base.fit.evaluations;
    // What --resume read back from history.csv rather than simulated again.
    int simulated = base.fit.simulated, reused = base.fit.reused;
    long steps = base.fit.steps;
    nlohmann::json timingModels = {{"base", base.wall_s}};
    for (const Assessment& a : done) {
        const fs::path folder = out / "candidates" / a.id;
        writeJsonFile((folder / "calibration.json").string(), calibrationJson(a));
        writeJsonFile((folder / "vehicle.calibrated.json").string(), modelVehicle(a));
        candJson.push_back({{"id", a.id},
                            {"heldout_residual_gain_pct", a.gain_pct},
                            {"criterion_name", "BIC"},
                            {"criterion", a.criterion},
                            {"parameters", parametersJson(a)},
                            {"added_parameters", a.model->addedParameterCount()},
                            {"heldout_residual_rms_mps2", std::sqrt(a.heldoutMs)},
                            {"fit_residual_rms_mps2", std::sqrt(a.fit.fitMeanSquare)},
                            {"heldout_run_gain_pct",
                             {{"mean", a.runs.gain_pct.mean}, {"standard_error", a.runs.gain_pct.standardError}}},
                            {"heldout_run_ms_reduction_mps2_sq",
                             {{"mean", a.runs.reduction.mean},
                              {"standard_error", a.runs.reduction.standardError},
                              {"t", a.runs.t}}},
                            {"significant", a.significant},
                            {"evaluations", a.fit.evaluations},
                            {"description", findExtension(a.id).description()}});
        evaluations += a.fit.evaluations;
        simulated += a.fit.simulated;
        reused += a.fit.reused;
        steps += a.fit.steps;
        timingModels[a.id] = a.wall_s;
    }
    const SignalFeatures* mf = measuredFeatures ? &*measuredFeatures : nullptr;
    nlohmann::json diagnosis = {
        {"verdict", {{"cause", verdict ? verdict->id : std::string("none")}, {"evidence", evidence}}},
        {"symptoms", symptomsJson(symptoms)},
        {"candidates", candJson},
        {"baseline",
         {{"heldout_residual_rms_mps2", baseRms},
          {"fit_residual_rms_mps2", std::sqrt(base.fit.fitMeanSquare)},
          {"criterion", base.criterion},
          {"parameters", parametersJson(base)},
          {"targets", targetsJson(data, mf, base.outcome)}}},
        {"extended",
         {{"id", verdict ? verdict->id : std::string("none")},
          {"heldout_residual_rms_mps2", std::sqrt(chosen.heldoutMs)},
          {"criterion", chosen.criterion},
          {"parameters", parametersJson(chosen)},
          {"targets", targetsJson(data, mf, chosen.outcome)}}},
        {"heldout",
         {{"fit", "average of the odd runs (" + std::to_string(data.fitRunCount) + ")"},
          {"heldout", "average of the even runs (" + std::to_string(data.heldoutRuns.size()) + ") and each even run"},
          {"window_s", {data.average.time_s[data.begin], data.average.time_s[data.end - 1]}},
          {"channels", data.channels},
          {"effective_sample_count", nEff},
          {"integrator_accuracy", vehicle.solver.accuracy},
          {"run_alignment", alignmentJson(data)},
          {"residual", "band-split: below " + fmt(data.split.split_hz) + " Hz sample by sample against the runs' average, in "
                       "each band of " + highBandsText(data.split) + " the RMS envelope of the runs' mean band power (" +
                       fmt(1e3 * data.split.smoothing_s) +
                       " ms smoothing, noise floor of [" + fmt(data.split.quietBegin_s) + ", " + fmt(data.split.quietEnd_s) +
                       "] s removed); a single run or model as one run"},
          {"criterion", "BIC = N ln(mean square held-out residual) + k ln(N)"},
          {"verdict_rule", "lowest BIC below the base model's, held-out gain >= minimum_gain_pct, and the mean over the "
                           "held-out runs of the reduction of each run's mean square residual > t_critical standard errors "
                           "(paired, one-sided Student t at false_alarm / candidates, Bonferroni)"},
          {"minimum_gain_pct", kMinimumGain_pct},
          {"false_alarm", kFalseAlarm},
          {"t_critical", tCritical},
          {"candidate_step_budget", stepBudget},
          {"fast", o.fast}}}};
    writeJsonFile((out / "vehicle.extended.json").string(), modelVehicle(chosen));
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeJsonFile((out / "timing.json").string(),
                  {{"wall_time_s", wall}, {"steps", steps}, {"evaluations", evaluations}, {"simulated", simulated},
                   {"reused_from_history", reused}, {"models_wall_time_s", timingModels}});
    writeJsonFile((out / "diagnosis.json").string(), diagnosis);

    DiagnosisRunSummary s;
    s.cause = verdict ? verdict->id : "none";
    s.gain_pct = verdict ? verdict->gain_pct : 0.0;
    s.baselineHeldoutRms_mps2 = baseRms;
    s.extendedHeldoutRms_mps2 = std::sqrt(chosen.heldoutMs);
    s.candidates = static_cast<int>(done.size());
    s.evaluations = evaluations;
    s.wallTime_s = wall;
    return s;
}

}  // namespace forkbench
