#include "diagnosis/diagnosis_run.h"
#include "diagnosis/diagnosis_assessment.h"
#include "diagnosis/diagnosis_base_parameters.h"
#include "diagnosis/diagnosis_evidence.h"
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
#include "common/parallel_for.h"
#include "common/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <exception>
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

/// The vehicle at the diagnosis's accuracy, its file, and the measured data, split.
struct DiagnosisInputs {
    VehicleSpec vehicle;
    nlohmann::json vehicleJson;  ///< keeps the file's accuracy
    DiagnosisData data;
    std::optional<SignalFeatures> measured;
};

DiagnosisInputs readInputs(const DiagnosisRunOptions& o, const Say& say) {
    std::optional<Excitation> excitation;
    if (!o.excitation.empty()) {
        excitation = findNamed(o.excitation, {Excitation::Contact, Excitation::Imposed});
        if (!excitation) throw InputError("--excitation: \"" + o.excitation + "\" (expected contact or imposed)");
    }
    VehicleSpec vehicle = readVehicleSpec(o.vehicleFile);
    vehicle.solver.accuracy = std::min(vehicle.solver.accuracy, kS.evaluationAccuracy);
    nlohmann::json vehicleJson = readVehicleJsonInlined(o.vehicleFile);
    if (excitation) {
        vehicle.excitation = *excitation;
        vehicleJson["excitation"] = o.excitation;
    }
    const MeasuredDataset dataset = readMeasuredDataset(o.testFolder);
    DiagnosisData data = makeDiagnosisData(dataset, vehicle.wheelbase_m(), o.fast ? kS.fastRecord_s : 0.0,
                                           kS.windowEndAfterRear_s);
    std::optional<SignalFeatures> measured;
    try {
        measured = extractFeatures(data.average, data.test, vehicle.wheelbase_m());
    } catch (const ComputationError& e) {
        say(std::string("measured pitch not identified (") + e.what() + "): pitch left out of the targets");
    }
    return {std::move(vehicle), std::move(vehicleJson), std::move(data), std::move(measured)};
}

/// Every extension of the catalogue that applies to the vehicle and the test and that the
/// vehicle does not have already, as a model warm-started at `warm`, in catalogue order.
std::vector<Assessment> selectCandidates(const VehicleSpec& vehicle, const TestDefinition& test,
                                         const ParameterMap& map, const std::vector<double>& warm, const Say& say) {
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

/// The criterion, gain and per-run test of each candidate against the base model, and the
/// verdict (null: none) and the candidate with the lowest criterion.
struct Judgement {
    double tCritical = 0;
    const Assessment* verdict = nullptr;
    const Assessment* best = nullptr;
};

Judgement judge(const Assessment& base, std::vector<Assessment>& done, std::size_t heldoutRuns, double nEff,
                const Say& say) {
    Judgement j;
    j.tCritical = perRunTCritical(heldoutRuns, done.size(), kS.falseAlarm);
    const double baseRms = std::sqrt(base.heldoutMs);
    std::vector<VerdictNumbers> numbers;
    for (Assessment& a : done) {
        a.criterion = heldoutCriterion(a.heldoutMs, a.k, nEff);
        a.gain_pct = heldoutGain_pct(baseRms, a.heldoutMs);
        a.runs = compareHeldoutRuns(base.runMs, a.runMs);
        numbers.push_back({a.criterion, a.gain_pct, a.runs.t});
    }
    const Verdict v = chooseVerdict(base.criterion, numbers, {kS.minimumGain_pct, j.tCritical});
    for (std::size_t i = 0; i < done.size(); ++i) {
        Assessment& a = done[i];
        a.significant = v.significant[i];
        say("candidate " + a.id + ": held-out gain " + numberText(a.gain_pct) + " %, per-run " +
            numberText(a.runs.gain_pct.mean) + " +- " + numberText(a.runs.gain_pct.standardError) +
            " % (mean square " + numberText(a.runs.reduction.mean) + " +- " +
            numberText(a.runs.reduction.standardError) + " lower, t = " + numberText(a.runs.t) + "), BIC " +
            criterionText(a.criterion) + " (base " + criterionText(base.criterion) + ")");
    }
    if (v.cause) j.verdict = &done[*v.cause];
    if (v.best) j.best = &done[*v.best];
    return j;
}

}  // namespace

DiagnosisRunSummary runDiagnosis(const DiagnosisRunOptions& o) {
    const Stopwatch clock;
    const Say say = [&](const std::string& m) {
        if (o.progress) o.progress(m);
    };
    checkRunLimits(o.jobs, o.maxEvaluations);
    const DiagnosisInputs in = readInputs(o, say);
    const DiagnosisData& data = in.data;
    const CalibrationSpec spec = diagnosisBaseParameters(o.fast);
    const ParameterMap map(spec, in.vehicle);
    const int maxEvals = o.maxEvaluations ? *o.maxEvaluations : (o.fast ? kS.fastEvaluations : kS.fullEvaluations);

    const fs::path out(o.outFolder);
    makeDirectories(out.string());
    removeDiagnosisResults(out.string());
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
    say("calibrating the base model (" + std::to_string(map.size()) + " parameters, fit on the " +
        std::to_string(data.fitRunCount) + " odd runs, " + std::to_string(data.heldoutRuns.size()) +
        " even runs held out)");
    Assessment base;
    base.model = std::make_unique<CandidateModel>(in.vehicle, map, map.initialPhysical(), "");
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
        selectCandidates(in.vehicle, data.test, map, warm, say), data,
        [&](const std::string& id) { return fitOptions(out / "candidates" / id); }, stepBudget, o.jobs, say);

    // 3. Held-out gain, criterion, significance, verdict.
    const Judgement j = judge(base, done, data.heldoutRuns.size(), nEff, say);

    // 4. Evidence and files.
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
                                 o.fast};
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
