#pragma once
/// The model-updating problem: measured targets, one simulated evaluation of a parameter
/// vector, and the objective and constraints the optimiser sees.
///
/// With e_k = (sim_k - measured_k) / measured_k the relative errors:
///   published (the study's eq. 3-4): minimise e_pk1^2 (the same minimiser as |pk1_m - pk1_s|,
///       smooth for the gradient methods) subject to
///       c_pitch = (e_pitch / tol_pitch)^2 - 1 <= 0 and c_pk2 = (e_pk2 / tol_pk2)^2 - 1 <= 0;
///   signal: minimise (1/C) sum_c sum_k (s_ck - m_ck)^2 / sum_k m_ck^2 over the spec's
///       channels c (FL_az, RL_az, CH_az) on [t_f + b, t_r + e], the same constraints and
///       c_pk1 = (e_pk1 / tol_pk1)^2 - 1 <= 0: pk1 is a short peak that carries little of
///       the signal's energy, so without it the least squares leave pk1 unfitted.
/// The tolerances of the constraints are the optimiser's (tighter than the published
/// acceptance, see OptimiserSpec). Evaluations simulate the record only as far as the
/// latest feature window needs (plus a margin for the rig's zero-phase low-pass); the
/// reported initial and calibrated targets come from the whole record.
#include "bench/vehicle_spec.h"
#include "calibration/calibration_spec.h"
#include "measurement/features.h"
#include "measurement/measured_dataset.h"
#include "calibration/parameter_map.h"
#include "calibration/record_objective.h"
#include "measurement/simulation.h"

#include <memory>
#include <string>
#include <vector>

namespace forkbench {

enum class ObjectiveKind { Published, Signal, Record };

/// "published", "signal" or "record" (record_objective.h: the default of calibrate).
/// @throws InputError for anything else.
ObjectiveKind parseObjectiveKind(const std::string& name);
std::string objectiveName(ObjectiveKind kind);

struct MeasuredTargets {
    double pk1_mps2 = 0, pk2_mps2 = 0, pitch_hz = 0;
    double t_pk1_s = 0, t_pk2_s = 0;
    FeatureWindows windows;
    TimeHistory average;  ///< the measured average (signal objective)
};

/// Features of the dataset's average.csv with the vehicle's wheelbase.
MeasuredTargets calcMeasuredTargets(const MeasuredDataset& dataset, double wheelbase_m);

struct TargetValues {
    double pk1_mps2 = 0, pk2_mps2 = 0, pitch_hz = 0;
    double signalResidual = 0;  ///< the signal objective's value (the record objective's for record)
    double bounce_hz = 0;       ///< record objective: the in-phase line (pitch_hz is then the antiphase line)
};

struct Evaluation {
    bool ok = false;
    std::string failure;           ///< the ComputationError's message when !ok
    TargetValues values;
    double objective = 0;
    std::vector<double> constraints;  ///< {c_pitch, c_pk2} (+ c_pk1 for signal); <= 0 feasible
    std::vector<double> residuals;    ///< the record objective's residual vector (empty otherwise)
    long steps = 0;
    double wall_s = 0;

    bool feasible() const;
    double maxViolation() const;   ///< max(0, max_i c_i)
};

class CalibrationProblem {
public:
    /// @throws InputError when a signal channel is missing or a window leaves the record.
    CalibrationProblem(VehicleSpec base, TestDefinition test, MeasuredTargets measured, ParameterMap map,
                       CalibrationSpec spec, ObjectiveKind kind);

    /// The record objective: its targets from the dataset's odd / even runs.
    /// @throws InputError as makeRecordTargets.
    void setRecordTargets(std::shared_ptr<const RecordTargets> targets);
    const RecordTargets* recordTargets() const { return record_.get(); }

    /// 2 for the published objective (pitch, pk2), 3 for the signal one (+ pk1), none for
    /// the record one (least squares, unconstrained but for the bounds).
    int constraintCount() const {
        return kind_ == ObjectiveKind::Signal ? 3 : kind_ == ObjectiveKind::Record ? 0 : 2;
    }
    /// Objective and constraints given to the optimiser for a failed simulation.
    static constexpr double kFailurePenalty = kCalibrationSettings.failurePenalty;

    /// One evaluation on the shortened record; thread-safe. A ComputationError of the
    /// simulation gives ok = false and the penalty values (the optimiser steps away).
    Evaluation evaluate(const std::vector<double>& physical) const;

    /// The whole record, modes included (initial and calibrated reports, identifiability);
    /// the record objective's evaluations simulate the whole record with the signal
    /// identification of the body lines and without the modes.
    /// @throws ComputationError
    SimulationOutcome simulate(const std::vector<double>& physical, bool wholeRecord) const;

    double objectiveOf(const TargetValues& v) const;
    std::vector<double> constraintsOf(const TargetValues& v) const;
    /// Normalised residuals (s_ck - m_ck) / sqrt(C sum_k m_ck^2), stacked by channel, so the
    /// signal objective is their sum of squares.
    std::vector<double> signalResiduals(const TimeHistory& channels) const;
    TargetValues targetsOf(const SimulationOutcome& o) const;

    const MeasuredTargets& measured() const { return measured_; }
    const ParameterMap& map() const { return map_; }
    const CalibrationSpec& spec() const { return spec_; }
    const VehicleSpec& baseVehicle() const { return base_; }
    const TestDefinition& test() const { return test_; }
    const TestDefinition& evaluationTest() const { return shortTest_; }
    ObjectiveKind kind() const { return kind_; }

private:
    /// The record objective's target values of a simulation whose residuals are known.
    TargetValues recordTargetValues(const SimulationOutcome& o, const std::vector<double>& residuals) const;

    VehicleSpec base_;
    TestDefinition test_, shortTest_;
    MeasuredTargets measured_;
    ParameterMap map_;
    CalibrationSpec spec_;
    ObjectiveKind kind_;
    std::size_t signalBegin_ = 0, signalEnd_ = 0;  ///< sample range [begin, end)
    std::vector<double> signalScale_;              ///< sqrt(C sum_k m_ck^2) per channel
    std::shared_ptr<const RecordTargets> record_;
};

}  // namespace forkbench
