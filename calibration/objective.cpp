#include "calibration/objective.h"

#include "common/errors.h"
#include "common/stopwatch.h"

#include <cmath>
#include <sstream>

namespace forkbench {

ObjectiveKind parseObjectiveKind(const std::string& name) {
    if (name == "published") return ObjectiveKind::Published;
    if (name == "signal") return ObjectiveKind::Signal;
    if (name == "record") return ObjectiveKind::Record;
    throw InputError("--objective: unknown objective \"" + name + "\" (expected record, published or signal)");
}

std::string objectiveName(ObjectiveKind kind) {
    return kind == ObjectiveKind::Published ? "published" : kind == ObjectiveKind::Signal ? "signal" : "record";
}

MeasuredTargets calcMeasuredTargets(const MeasuredDataset& dataset, double wheelbase_m) {
    const SignalFeatures f = extractFeatures(dataset.average, dataset.test, wheelbase_m);
    MeasuredTargets m;
    m.pk1_mps2 = f.pk1.value_mps2;
    m.t_pk1_s = f.pk1.time_s;
    m.pk2_mps2 = f.pk2.value_mps2;
    m.t_pk2_s = f.pk2.time_s;
    m.pitch_hz = f.pitch.pitch_hz;
    m.windows = f.windows;
    m.average = dataset.average;
    return m;
}

bool Evaluation::feasible() const {
    for (double c : constraints)
        if (!(c <= 0)) return false;
    return true;
}

double Evaluation::maxViolation() const {
    double v = 0;
    for (double c : constraints) v = std::max(v, std::isfinite(c) ? c : 1e300);
    return v;
}

CalibrationProblem::CalibrationProblem(VehicleSpec base, TestDefinition test, MeasuredTargets measured,
                                       ParameterMap map, CalibrationSpec spec, ObjectiveKind kind)
    : base_(std::move(base)), test_(std::move(test)), measured_(std::move(measured)), map_(std::move(map)),
      spec_(std::move(spec)), kind_(kind) {
    const FeatureWindows& w = measured_.windows;
    const double signalBegin_s = w.frontImpact_s + spec_.signal.beginAfterFrontImpact_s;
    const double signalEnd_s = w.rearImpact_s + spec_.signal.endAfterRearImpact_s;
    const double step = 1.0 / test_.sample_rate_hz;
    const double recordEnd_s = test_.sampleCount() * step;
    {
        std::ostringstream msg;
        if (!(signalBegin_s >= 0 && signalEnd_s <= recordEnd_s && signalBegin_s < signalEnd_s)) {
            msg << spec_.file << ": signal: the window [t_f + " << spec_.signal.beginAfterFrontImpact_s << ", t_r + "
                << spec_.signal.endAfterRearImpact_s << "] = [" << signalBegin_s << ", " << signalEnd_s
                << "] s must lie inside the record [0, " << recordEnd_s << "] s";
            throw InputError(msg.str());
        }
    }
    // Shortened record: the pk2 window and the signal window plus 0.1 s for the rig's
    // zero-phase low-pass, on the sample grid; never longer than the record.
    const double needed_s = std::max(w.pk2End_s, signalEnd_s);
    shortTest_ = test_;
    const double samples = std::ceil((needed_s + 0.1) * test_.sample_rate_hz);
    shortTest_.record_length_s = std::min(test_.record_length_s, samples / test_.sample_rate_hz);

    const TimeHistory& avg = measured_.average;
    const SampleRange signal = sampleRangeOf(avg, signalBegin_s, signalEnd_s);
    signalBegin_ = signal.first;
    signalEnd_ = signal.end;
    spec_.signal.channels = resolveChannelRoles(spec_.signal.channels, test_, spec_.file + ": signal.channels");
    const double C = static_cast<double>(spec_.signal.channels.size());
    for (const std::string& name : spec_.signal.channels) {
        const Channel* c = avg.find(name);
        if (!c)
            throw InputError(spec_.file + ": signal.channels: \"" + name + "\" is not a column of " + test_.folder +
                             "/average.csv");
        double sum = 0;
        for (std::size_t k = signalBegin_; k < signalEnd_; ++k) sum += c->values[k] * c->values[k];
        if (!(sum > 0))
            throw InputError(spec_.file + ": signal.channels: \"" + name + "\" is zero throughout the window");
        signalScale_.push_back(std::sqrt(C * sum));
    }
}

void CalibrationProblem::setRecordTargets(std::shared_ptr<const RecordTargets> targets) { record_ = std::move(targets); }

SimulationOutcome CalibrationProblem::simulate(const std::vector<double>& physical, bool wholeRecord) const {
    const VehicleSpec v = map_.apply(base_, physical);
    SimulationOptions options;
    options.computeModes = wholeRecord || kind_ != ObjectiveKind::Record;
    // The record objective compares the body lines identified from the signals, which need
    // the whole record (the two lines 0.6 Hz apart are resolved only over several seconds).
    options.identifyPitchSignal = kind_ == ObjectiveKind::Record || wholeRecord;
    return simulateBumpTest(v, wholeRecord || kind_ == ObjectiveKind::Record ? test_ : shortTest_, options);
}

std::vector<double> CalibrationProblem::signalResiduals(const TimeHistory& channels) const {
    std::vector<double> r;
    if (channels.sampleCount() < signalEnd_) {
        std::ostringstream msg;
        msg << "signal objective: the simulated record has " << channels.sampleCount() << " samples, the window needs "
            << signalEnd_;
        throw ComputationError(msg.str());
    }
    r.reserve(spec_.signal.channels.size() * (signalEnd_ - signalBegin_));
    for (std::size_t c = 0; c < spec_.signal.channels.size(); ++c) {
        const auto& s = channels.get(spec_.signal.channels[c]).values;
        const auto& m = measured_.average.get(spec_.signal.channels[c]).values;
        for (std::size_t k = signalBegin_; k < signalEnd_; ++k) r.push_back((s[k] - m[k]) / signalScale_[c]);
    }
    return r;
}

TargetValues CalibrationProblem::targetsOf(const SimulationOutcome& o) const {
    TargetValues v;
    v.pk1_mps2 = o.pk1.value_mps2;
    v.pk2_mps2 = o.pk2.value_mps2;
    v.pitch_hz = o.pitchModal_hz;
    if (kind_ == ObjectiveKind::Record && record_)
        return recordTargetValues(o, recordResiduals(*record_, spec_.record, o.run.channels, recordFeaturesOf(o)));
    double sum = 0;
    for (double x : signalResiduals(o.run.channels)) sum += x * x;
    v.signalResidual = sum;
    return v;
}

TargetValues CalibrationProblem::recordTargetValues(const SimulationOutcome& o, const std::vector<double>& residuals) const {
    TargetValues v;
    v.pk1_mps2 = o.pk1.value_mps2;
    v.pk2_mps2 = o.pk2.value_mps2;
    const RecordFeatures f = recordFeaturesOf(o);
    v.pitch_hz = f.linesFound ? f.pitch_hz : std::nan("");
    v.bounce_hz = f.linesFound ? f.bounce_hz : std::nan("");
    for (double x : residuals) v.signalResidual += x * x;
    return v;
}

double CalibrationProblem::objectiveOf(const TargetValues& v) const {
    if (kind_ == ObjectiveKind::Signal || kind_ == ObjectiveKind::Record) return v.signalResidual;
    const double e = (v.pk1_mps2 - measured_.pk1_mps2) / measured_.pk1_mps2;
    return e * e;
}

std::vector<double> CalibrationProblem::constraintsOf(const TargetValues& v) const {
    if (kind_ == ObjectiveKind::Record) return {};
    const double ePitch = (v.pitch_hz - measured_.pitch_hz) / measured_.pitch_hz /
                          (spec_.optimiser.pitchConstraintTolerance_pct / 100.0);
    const double ePk2 = (v.pk2_mps2 - measured_.pk2_mps2) / measured_.pk2_mps2 /
                        (spec_.optimiser.pk2ConstraintTolerance_pct / 100.0);
    // A model without a pitch mode cannot meet the constraint.
    std::vector<double> c{std::isfinite(ePitch) ? ePitch * ePitch - 1.0 : kFailurePenalty, ePk2 * ePk2 - 1.0};
    if (kind_ == ObjectiveKind::Signal) {
        const double ePk1 = (v.pk1_mps2 - measured_.pk1_mps2) / measured_.pk1_mps2 /
                            (spec_.optimiser.pk1ConstraintTolerance_pct / 100.0);
        c.push_back(ePk1 * ePk1 - 1.0);
    }
    return c;
}

Evaluation CalibrationProblem::evaluate(const std::vector<double>& physical) const {
    const Stopwatch clock;
    Evaluation e;
    try {
        const SimulationOutcome o = simulate(physical, false);
        if (kind_ == ObjectiveKind::Record) {
            if (!record_) throw ComputationError("record objective: no targets set");
            e.residuals = recordResiduals(*record_, spec_.record, o.run.channels, recordFeaturesOf(o));
            e.values = recordTargetValues(o, e.residuals);  // the residuals once per evaluation
        } else {
            e.values = targetsOf(o);
        }
        e.objective = objectiveOf(e.values);
        e.constraints = constraintsOf(e.values);
        e.steps = o.run.steps;
        e.ok = std::isfinite(e.objective);
        if (!e.ok) e.failure = "the objective is not finite";
    } catch (const ComputationError& err) {
        e.ok = false;
        e.failure = err.what();
    }
    if (!e.ok) {
        e.objective = kFailurePenalty;
        e.constraints.assign(constraintCount(), kFailurePenalty);
    }
    e.wall_s = clock.elapsed_s();
    return e;
}

}  // namespace forkbench
