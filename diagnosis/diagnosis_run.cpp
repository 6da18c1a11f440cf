#include "diagnosis/diagnosis_run.h"
#include "diagnosis/diagnosis_assessment.h"
#include "diagnosis/diagnosis_base_parameters.h"
#include "diagnosis/diagnosis_control.h"
#include "diagnosis/diagnosis_evidence.h"
#include "diagnosis/diagnosis_inputs.h"
#include "diagnosis/diagnosis_result.h"
#include "diagnosis/diagnosis_settings.h"
#include "diagnosis/diagnosis_verdict.h"
#include "bench/extensions/model_extension.h"
#include "bench/vehicle_file.h"
#include "common/named_choice.h"
#include "calibration/run_limits.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"
#include "common/output_folder.h"
#include "common/parallel_for.h"
#include "common/remote_work.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <exception>
#include <set>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace forkbench {

namespace fs = std::filesystem;

namespace {

constexpr const DiagnosisSettings& kS = kDiagnosisSettings;
using Say = std::function<void(const std::string&)>;

/// Every extension of the catalogue that applies to the vehicle and the test and that the
/// vehicle does not have already, as a model warm-started at `warm`, in catalogue order.
std::vector<Assessment> selectCandidates(const VehicleSpec& vehicle, const DiagnosisData& data,
                                         const ParameterMap& map, const std::vector<double>& warm, const Say& say) {
    const TestDefinition& test = data.test;
    std::vector<Assessment> candidates;
    for (const auto& ext : extensionCatalogue()) {
        const std::string id = ext->id();
        if (const std::optional<std::string> why = ext->whyNotApplicable(vehicle, test)) {
            say("candidate " + id + " skipped: " + *why);
            continue;
        }
        const bool already = std::any_of(vehicle.extensions.begin(), vehicle.extensions.end(),
                                         [&](const ExtensionSetting& s) { return s.id == id; });
        if (already) {
            say("candidate " + id + " skipped: the vehicle file has it on already");
            continue;
        }
        Assessment a;
        a.id = id;
        try {
            a.model = std::make_unique<CandidateModel>(vehicle, map, warm, id);
            a.signature = resolveSignature(id, ext->signature(vehicle, test), data);
        } catch (const InputError& e) {
            say("candidate " + id + " skipped: " + e.what());
            continue;
        }
        candidates.push_back(std::move(a));
    }
    return candidates;
}

/// Fits and assesses the candidates on `jobs` threads; one whose fit fails with a
/// ComputationError is dropped (and said so), any other error is rethrown.
std::vector<Assessment> fitCandidates(std::vector<Assessment> candidates, const DiagnosisData& data,
                                      const std::function<CandidateFitOptions(const std::string&)>& fitOptions,
                                      long stepBudget, int jobs, const Say& say) {
    std::mutex sayMutex;
    const std::vector<std::exception_ptr> errors = parallelForEach(candidates.size(), jobs, [&](std::size_t i) {
        Assessment& a = candidates[i];
        const Stopwatch clock;
        CandidateFitOptions f = fitOptions(a.id);
        f.stepBudget = stepBudget;
        f.progress = [&](const std::string& m) {
            std::lock_guard<std::mutex> lock(sayMutex);
            say(m);
        };
        a.fit = fitCandidate(*a.model, data, f);
        assess(a, data);
        a.wall_s = clock.elapsed_s();
    });
    std::vector<Assessment> done;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        if (errors[i]) {
            try {
                std::rethrow_exception(errors[i]);
            } catch (const ComputationError& e) {
                say("candidate " + candidates[i].id + " dropped: " + e.what());
                continue;
            }
        }
        done.push_back(std::move(candidates[i]));
    }
    return done;
}

/// Which vehicle file the diagnosis started from, whether a calibration made it, and what it
/// refits (diagnosis.json "base_vehicle").
nlohmann::json baseVehicleJson(const DiagnosisRunOptions& o, const DiagnosisInputs& in, const ParameterMap& map) {
    nlohmann::json j = {{"file", o.vehicleFile},
                        {"from_calibration", in.calibration.has_value()},
                        {"refitted", map.names()}};
    if (in.calibration) {
        std::vector<std::string> fixed;
        for (const ParameterSpec& p : in.calibration->notIdentified.parameters) fixed.push_back(p.name);
        j["calibration"] = {{"objective", in.calibration->objective},
                            {"algorithm", in.calibration->algorithm},
                            {"test", in.calibration->test},
                            {"not_identified", fixed}};
        j["note"] = "the base model refits the parameters its calibration identified, from their calibrated values; "
                    "the rest stay at the calibration's values and form the control's pool";
    } else {
        j["note"] = "not a calibrated file: the base model fits data/diagnosis/base-parameters*.json from the file's "
                    "values";
    }
    return j;
}

/// The signature and absorbing checks of each candidate (diagnosis_physics_checks.h).
void checkSignatures(const Assessment& base, std::vector<Assessment>& done, const DiagnosisData& data) {
    for (Assessment& a : done) {
        PhysicsChecks& c = a.checks;
        if (a.signature) {
            c.signature.evaluated = true;
            c.signature.baseRms = signatureResidualRms(data, *a.signature, base.bands, data.heldoutBands);
            c.signature.candidateRms = signatureResidualRms(data, *a.signature, a.bands, data.heldoutBands);
            c.signature.gain_pct = c.signature.baseRms > 0
                                       ? 100.0 * (c.signature.baseRms - c.signature.candidateRms) / c.signature.baseRms
                                       : 0.0;
            c.absorbing = findAbsorbing(*a.model, a.fit.physical, a.signature->declared.effectParameters);
        }
    }
}

/// Each candidate against the control with its number of added parameters, if one was fitted.
void checkControls(std::vector<Assessment>& done, const std::vector<Assessment>& controls) {
    for (Assessment& a : done) {
        PhysicsChecks& c = a.checks;
        const int k = a.model->addedParameterCount();
        for (const Assessment& control : controls)
            if (control.model->addedParameterCount() == k) {
                c.control.available = true;
                c.control.id = control.id;
                c.control.controlHeldoutRms = std::sqrt(control.heldoutMs);
                c.control.beaten = a.heldoutMs < control.heldoutMs;
            }
    }
}

/// The criterion, gain and per-run test of each candidate (and control) against the base
/// model, and the verdict (null: none) and the candidate with the lowest criterion.
struct Judgement {
    double tCritical = 0;
    const Assessment* verdict = nullptr;
    const Assessment* best = nullptr;
};

void scoreAgainstBase(const Assessment& base, Assessment& a, double nEff) {
    a.criterion = heldoutCriterion(a.heldoutMs, a.k, nEff);
    a.gain_pct = heldoutGain_pct(std::sqrt(base.heldoutMs), a.heldoutMs);
    a.runs = compareHeldoutRuns(base.runMs, a.runMs);
}

/// The candidates' criterion, gain, per-run test and significance, and the verdict from
/// them and the checks made so far.
Verdict scoreCandidates(const Assessment& base, std::vector<Assessment>& done, double nEff, double tCritical) {
    std::vector<VerdictNumbers> numbers;
    for (Assessment& a : done) {
        scoreAgainstBase(base, a, nEff);
        numbers.push_back(verdictNumbers(a));
    }
    const Verdict v = chooseVerdict(base.criterion, numbers, {kS.minimumGain_pct, tCritical});
    for (std::size_t i = 0; i < done.size(); ++i) done[i].significant = v.significant[i];
    return v;
}

double tCriticalFor(const DiagnosisData& data, std::size_t candidates) {
    return perRunTCritical(data.heldoutRuns.size(), candidates, kS.falseAlarm);
}

Judgement judge(const Assessment& base, std::vector<Assessment>& done, std::vector<Assessment>& controls,
                const DiagnosisData& data, double nEff, const Say& say) {
    Judgement j;
    j.tCritical = tCriticalFor(data, done.size());
    for (Assessment& c : controls) scoreAgainstBase(base, c, nEff);
    checkControls(done, controls);
    const Verdict v = scoreCandidates(base, done, nEff, j.tCritical);
    for (const Assessment& c : controls)
        say(c.id + " (" + std::to_string(c.model->addedParameterCount()) + " free base terms): held-out gain " +
            numberText(c.gain_pct) + " %, BIC " + criterionText(c.criterion));
    for (std::size_t i = 0; i < done.size(); ++i) {
        const Assessment& a = done[i];
        std::string checks;
        for (const std::string& r : a.checks.reasons()) checks += "; " + r;
        say("candidate " + a.id + ": held-out gain " + numberText(a.gain_pct) + " %, in its signature " +
            numberText(a.checks.signature.gain_pct) + " %, per-run " + numberText(a.runs.gain_pct.mean) + " +- " +
            numberText(a.runs.gain_pct.standardError) + " % (t = " + numberText(a.runs.t) + "), BIC " +
            criterionText(a.criterion) + " (base " + criterionText(base.criterion) + ")" + checks);
    }
    if (v.cause) j.verdict = &done[*v.cause];
    if (v.best) j.best = &done[*v.best];
    return j;
}

/// Significant, below the base model's criterion, its signature fell, nothing absorbing:
/// everything but the control (the candidates scored, scoreCandidates).
bool isContender(const Assessment& base, const Assessment& a) {
    return a.significant && a.criterion < base.criterion && a.checks.signature.fell() && a.checks.absorbing.empty();
}

/// The controls: for every number of added parameters among the contenders, the base model
/// with that many pool terms free (diagnosis_control.h), fitted like a candidate.
struct Controls {
    CalibrationSpec pool;
    std::vector<PoolSensitivity> ranked;
    std::deque<ParameterMap> maps;  ///< the models hold references to them
    std::vector<Assessment> models;
};

Controls buildControls(const DiagnosisInputs& in, const CalibrationSpec& spec, const ParameterMap& map,
                       const Assessment& base, const std::vector<Assessment>& done, long stepBudget,
                       const DiagnosisRunOptions& o, const Say& say) {
    Controls c;
    c.pool = controlPool(map, in.calibration, o.vehicleFile, base.model->vehicle(base.fit.physical));
    // A control decides only between a candidate that passes every other test and the
    // verdict: only their numbers of added parameters need one.
    std::set<int> ks;
    for (const Assessment& a : done)
        if (a.model->addedParameterCount() > 0 && isContender(base, a)) ks.insert(a.model->addedParameterCount());
    if (c.pool.parameters.empty()) {
        say("control: no pool of free base terms");
        return c;
    }
    if (ks.empty()) {
        say("control: not needed, no candidate passes the other tests");
        return c;
    }
    const std::vector<double> warm(base.fit.physical.begin(), base.fit.physical.begin() + static_cast<long>(map.size()));
    const double baseMs = evaluateCandidate(*base.model, in.data, base.fit.physical, stepBudget).values.signalResidual;
    say("control: probing " + std::to_string(c.pool.parameters.size()) + " free base terms for the held-out residual");
    c.ranked = rankPool(in.vehicle, spec, warm, c.pool, in.data, baseMs, stepBudget, simulationThreads(o.jobs));
    for (int k : ks) {
        const CalibrationSpec cs = controlSpec(spec, c.pool, c.ranked, k);
        const std::size_t added = cs.parameters.size() - spec.parameters.size();
        if (added == 0) continue;
        c.maps.emplace_back(cs, in.vehicle);
        const ParameterMap& m = c.maps.back();
        std::vector<double> start = warm;
        const std::vector<double> initial = m.initialPhysical();
        start.insert(start.end(), initial.end() - static_cast<long>(added), initial.end());
        Assessment a;
        a.model = std::make_unique<CandidateModel>(in.vehicle, m, start, "", added);
        a.id = a.model->label();
        if (std::any_of(c.models.begin(), c.models.end(), [&](const Assessment& x) { return x.id == a.id; })) continue;
        c.models.push_back(std::move(a));
    }
    return c;
}

}  // namespace

DiagnosisRunSummary runDiagnosis(const DiagnosisRunOptions& o) {
    const Stopwatch clock;
    const Say say = [&](const std::string& m) {
        if (o.progress) o.progress(m);
    };
    checkRunLimits(o.jobs, o.maxEvaluations);
    const DiagnosisInputs in = readDiagnosisInputs(o, say);
    const DiagnosisData& data = in.data;
    // A calibrated vehicle: refit what its calibration found identifiable, from its values.
    const CalibrationSpec spec = in.calibration ? in.calibration->identified : diagnosisBaseParameters(o.fast);
    const ParameterMap map(spec, in.vehicle);
    const int maxEvals = o.maxEvaluations ? *o.maxEvaluations : (o.fast ? kS.fastEvaluations : kS.fullEvaluations);

    const fs::path out(o.outFolder);
    const OutputFolderLock lock(out.string(), "diagnose");
    removeDiagnosisResults(out.string(), o.resume);
    auto fitOptions = [&](const fs::path& folder) {
        makeDirectories(folder.string());
        CandidateFitOptions f;
        f.maxEvaluations = maxEvals;
        f.xTolerance = o.fast ? kS.fastXTolerance : kS.fullXTolerance;
        f.resume = o.resume;
        f.historyFile = (folder / "history.csv").string();
        f.progress = say;
        return f;
    };

    // 1. The base model.
    say("calibrating the base model (" + std::to_string(map.size()) + " parameters" +
        (in.calibration ? ", those its calibration (" + in.calibration->objective + ") identified, from its values"
                        : std::string()) +
        ", fit on the " + std::to_string(data.fitRunCount) + " odd runs, " + std::to_string(data.heldoutRuns.size()) +
        " even runs held out)");
    Assessment base;
    base.model = std::make_unique<CandidateModel>(in.vehicle, map, map.initialPhysical(), "", 0, in.calibration.has_value());
    {
        const Stopwatch baseClock;
        CandidateFitOptions f = fitOptions(out / "baseline");
        f.polishEvaluations = maxEvals / kS.polishDivisor;
        base.fit = fitCandidate(*base.model, data, f);
        assess(base, data);
        base.wall_s = baseClock.elapsed_s();
    }
    const long stepBudget = kS.stepBudgetFactor * base.fit.maxEvaluationSteps;
    const std::vector<double> warm(base.fit.physical.begin(), base.fit.physical.begin() + static_cast<long>(map.size()));
    const double nEff = effectiveSampleCount(data, base.outcome.run.channels, data.heldoutAverage);
    base.criterion = heldoutCriterion(base.heldoutMs, base.k, nEff);
    say("base model: held-out rms " + numberText(std::sqrt(base.heldoutMs)) + " m/s^2, effective samples " +
        numberText(nEff));

    // 2. The candidates, fitted in parallel.
    std::vector<Assessment> done = fitCandidates(
        selectCandidates(in.vehicle, data, map, warm, say), data,
        [&](const std::string& id) { return fitOptions(out / "candidates" / id); }, stepBudget, simulationThreads(o.jobs), say);

    // 3. The controls: as many free base terms as each contender adds, fitted alike.
    checkSignatures(base, done, data);
    scoreCandidates(base, done, nEff, tCriticalFor(data, done.size()));
    Controls controls = buildControls(in, spec, map, base, done, stepBudget, o, say);
    controls.models = fitCandidates(
        std::move(controls.models), data,
        [&](const std::string& id) { return fitOptions(out / "controls" / id); }, stepBudget, simulationThreads(o.jobs), say);

    // 4. Held-out gain, criterion, significance, signature, absorbing, control, verdict.
    const Judgement j = judge(base, done, controls.models, data, nEff, say);

    // 5. Evidence and files.
    const SignalFeatures* measured = in.measured ? &*in.measured : nullptr;
    const DiagnosisResult result{data,
                                 measured,
                                 in.vehicleJson,
                                 map,
                                 in.vehicle.solver.accuracy,
                                 base,
                                 done,
                                 j.verdict,
                                 reportedSymptoms(data, base, measured),
                                 evidenceLines(data, base, j.verdict, j.best, j.tCritical, nEff),
                                 nEff,
                                 j.tCritical,
                                 stepBudget,
                                 o.fast,
                                 controls.models,
                                 controls.ranked,
                                 baseVehicleJson(o, in, map),
                                 j.verdict ? j.verdict : j.best};
    const DiagnosisTotals totals = writeDiagnosisResults(o.outFolder, result, clock);

    const Assessment& chosen = j.verdict ? *j.verdict : base;
    DiagnosisRunSummary s;
    s.cause = j.verdict ? j.verdict->id : "none";
    s.gain_pct = j.verdict ? j.verdict->gain_pct : 0.0;
    s.baselineHeldoutRms_mps2 = std::sqrt(base.heldoutMs);
    s.extendedHeldoutRms_mps2 = std::sqrt(chosen.heldoutMs);
    s.candidates = static_cast<int>(done.size());
    s.evaluations = totals.evaluations;
    s.wallTime_s = totals.wall_s;
    return s;
}

}  // namespace forkbench
