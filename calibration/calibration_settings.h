#pragma once
/// Every constant of the calibration in one place, each with its reason. The calibration
/// spec's defaults (calibration_spec.h: a spec file may override those) are these values,
/// and the help text of `forkbench calibrate` quotes them. The bundled spec,
/// data/calibration/published.json, writes the same values out. Constants that define an
/// algorithm as published (ISRES's gamma, alpha, phi and mu = lambda / 7; MLSL's sigma = 4
/// and critical distance) stay beside the algorithm they define, with its reference.
#include <cstdint>

namespace forkbench {

struct CalibrationSettings {
    // --- The published acceptance (the study, docs/reference-figures.md) --------------------
    /// The study accepts a model whose first and second acceleration peaks are within 10 %
    /// and whose pitch frequency is within 5 % of the measured ones.
    double pk1Tolerance_pct = 10.0;
    double pk2Tolerance_pct = 10.0;
    double pitchTolerance_pct = 5.0;

    // --- The optimiser's constraints -----------------------------------------------------------
    /// Half the published tolerances: tighter than the acceptance, so the answer does not sit
    /// on the acceptance boundary (the optimiser works on the shortened record; the
    /// acceptance is judged on the whole one).
    double pk2ConstraintTolerance_pct = 5.0;
    double pitchConstraintTolerance_pct = 2.5;
    /// The signal objective's pk1 constraint (pk1 is not its objective), as pk2's.
    double pk1ConstraintTolerance_pct = 5.0;
    /// The published objective stops at a feasible point with |pk1 error| at or below 1 %,
    /// a tenth of the acceptance: closer is not asked for, and the evaluations are saved
    /// (0 in a spec: run to the optimiser's own convergence).
    double stopPk1Error_pct = 1.0;

    // --- The optimiser ---------------------------------------------------------------------------
    /// Default evaluation cap (the spec's optimiser.max_evaluations; --max-evals overrides
    /// it): bounds the run time, every evaluation being one simulation.
    int maxEvaluations = 300;
    /// Initial step in optimiser coordinates (COBYLA's rhobeg, the ISRES/MLSL scales): the
    /// coordinates are relative changes of order one (parameter_map.h), 0.5 in ln x is a
    /// factor 1.65.
    double initialStep = 0.5;
    /// Stop when a step in optimiser coordinates is below this: a 0.1 % change of a
    /// parameter.
    double xTolerance = 1e-3;
    /// Forward-difference step in optimiser coordinates (auglag, ipopt, identifiability): a
    /// 5 % change of a parameter; calibration.json's identifiability quotes it.
    double finiteDifferenceStep = 0.05;
    /// MLSL's local COBYLA searches start with this fraction of initialStep (they start
    /// from sample points spread over the box, not from the vehicle file's values).
    double multistartStepFactor = 0.5;
    /// ISRES population when the spec gives 0: 10 (n + 1) for n unknowns.
    int isresPopulationPerUnknown = 10;
    /// MLSL sample points when the spec gives 0: 4 (n + 1) for n unknowns (at most half of
    /// the evaluation cap, mlsl_optimizer.cpp).
    int multistartSamplesPerUnknown = 4;
    /// MLSL local searches at most: each gets an equal share of the remaining budget, so
    /// more searches leave each fewer evaluations.
    int multistartStarts = 2;
    /// Seed of the stochastic optimisers (ISRES, MLSL): results are reproducible.
    std::uint64_t seed = 20200101;
    /// Relative objective tolerance of NLopt's AUGLAG and its local MMA (the step
    /// tolerance above is the primary stop).
    double nloptRelativeObjectiveTolerance = 1e-6;
    /// Ipopt's tolerances ("tol", "acceptable_tol") and iteration cap ("max_iter"): the
    /// evaluation cap, not max_iter, ends a run.
    double ipoptTolerance = 1e-6;
    double ipoptAcceptableTolerance = 1e-4;
    int ipoptMaxIterations = 10000;
    /// Objective and every constraint of a failed simulation (and the pitch constraint of a
    /// model without a pitch mode): above the values of a running model near the
    /// acceptance (a constraint is (error / tolerance)^2 - 1), so the optimiser steps away.
    double failurePenalty = 10.0;

    // --- The whole-signal objective ---------------------------------------------------------
    /// The channels, by their role in the test (common/test_definition.h): the reference
    /// channel (FL_az), the first rear hub's (RL_az) and the chassis's (CH_az) vertical
    /// accelerations.
    const char* signalChannels[3] = {"{reference}", "{rear}", "{chassis}"};
    /// The window [t_f - 0.05 s, t_r + 0.8 s] around the front (t_f) and rear (t_r)
    /// impacts: from just before the front wheel meets the obstacle to 0.8 s after the rear
    /// wheel does.
    double signalBeginAfterFrontImpact_s = -0.05;
    double signalEndAfterRearImpact_s = 0.8;

    // --- The record objective (record_objective.h; the default of calibrate) ---------------
    /// The record is compared below 12 Hz: the study finds nothing relevant above it, and the
    /// body lines (3-4 Hz), the rebounds and their decay lie well below.
    double recordLowpass_hz = 12.0;
    /// Order of the single-pass design of the zero-phase Butterworth (the rig's convention,
    /// bench/bump_test.h): order 8 and -6 dB at the cut after the forward-backward pass.
    int recordLowpassOrder = 4;
    /// The record residuals every 5 ms (200 Hz): 16 samples per period at 12 Hz, so the
    /// filtered shape is resolved; finer adds only correlated samples.
    double recordResidualStep_s = 0.005;
    /// The project's targets for the features (tighter than the study's 10 / 10 / 5 %).
    double recordPk1Tolerance_pct = 3.0;
    double recordPk2Tolerance_pct = 3.0;
    double recordPitchTolerance_pct = 1.0;
    double recordBounceTolerance_pct = 3.0;
    /// The record block weighs 1 (its sum of squares is the mean over the channels of the
    /// squared relative RMS error); the feature weight 0 means 1 / sqrt(N), N the independent
    /// samples of the low-passed record (record_objective.h): a feature weighs as much as one
    /// of them.
    double recordWeight = 1.0;
    double featureWeight = 0.0;
    /// The high band of the same channels (record_objective.h): their envelopes above 40 Hz
    /// in octaves up to the rig's low-pass (measurement/band_split_residual.h), every 10 ms
    /// (the envelopes are smoothed over 20 ms, so finer samples add nothing independent).
    /// The block weighs 1 and is scaled by each channel's record RMS like the record block,
    /// so an error of 1 m/s^2 costs the same in the high band as in the record (the
    /// diagnosis's band-split residual measures alike). Why at all: below 12 Hz the record
    /// does not see the damping of the hub bushings and of the contacts, which sets how the
    /// impacts ring from 40 to 400 Hz, and the unfiltered peaks (pk1, pk2) and the hub loads'
    /// high-cycle content with it; left to itself the fit puts those terms anywhere along the
    /// flat directions, and the diagnosis's knock signatures then read the base's wrong
    /// ringing. Why not heavier (each band by its own energy): the ringing is a small part of
    /// a channel's signal, and a model that cannot ring like the truck would then trade the
    /// record, which the loads follow, for it.
    double highBandWeight = 1.0;
    double highBandSplit_hz = 40.0;
    double highBandStep_s = 0.01;
    /// The high band also of each record sensor's fore-aft channel (FL_ax beside FL_az, ...):
    /// the hub bushings' fore-aft stiffness is a calibration unknown, and only the fore-aft
    /// channels see how the hubs ring in x at the impacts. Off by default: on the bundled
    /// Traigo 80 data the fit then traded the rear hub's fore-aft ringing (relative envelope
    /// error 5.8 -> 11.3) for the record, and the held-out high band got worse as a whole
    /// (4.61 -> 5.1): the model's rear hub sensor sits behind a fore-aft bushing and cannot
    /// ring in x like the truck's, a structural mismatch that no bushing term fixes.
    bool highBandForeAft = false;
    /// A body line the simulated record does not show counts as ten tolerances off.
    double lineFailureResidual = 10.0;
    /// Levenberg-Marquardt (Ceres): iterations at most, and the stops on convergence: a
    /// relative cost change below 1e-4 or a step below 1e-3 in optimiser coordinates (a 0.1 %
    /// change of a parameter: below the simulation's own noise). Not 1e-3 on the cost: Ceres
    /// tests it on every accepted step, and after a run of rejected ones the first accepted
    /// step from a freshly shrunk trust region can gain that little far from the optimum
    /// (seen: a stop at a cost of 0.187 that 15 more iterations took to 0.142).
    ///
    /// Secant Jacobians (calibration/least_squares.h): after the finite differences at the
    /// start, each Jacobian is a Broyden update from the points evaluated since (1000: in
    /// effect until the search converges), and a convergence on a secant Jacobian is
    /// confirmed by finite differences there. Measured on the bundled Traigo 80 record
    /// calibration (21 unknowns, 2 jobs), with the obstacle dmax bounded at 30 times the
    /// file's value: finite differences for every Jacobian took 446 runs and 223 s and stopped
    /// at 25 iterations at a cost of 0.133; refreshed after every 3 secants 153 runs, 83 s,
    /// cost 0.111 (25 iterations); secants throughout, 60 iterations allowed, 114 runs, 67 s,
    /// converged at 0.110. With the bundled spec's bound of 10 times: 124 runs, 75 s (median
    /// of 3), converged at 0.114. An iteration now costs one simulation, so 60 iterations are
    /// allowed.
    int lmMaxIterations = 60;
    int lmBroydenUpdates = 1000;
    double lmFunctionTolerance = 1e-4;
    double lmParameterTolerance = 1e-3;
    double lmGradientTolerance = 1e-10;
    /// Confidence intervals: 95 % (two-sided normal quantile 1.96); a parameter is fixed by
    /// the data when its interval spans less than half its bound range in optimiser
    /// coordinates.
    double confidenceQuantile = 1.96;
    double identifiedIntervalFraction = 0.5;

    // --- Identifiability (identifiability.h) --------------------------------------------------
    /// A singular value counts towards the rank when at least 1 % of the largest (and at
    /// least minSensitivity).
    double relativeSingularValue = 0.01;
    /// A parameter whose normalised sensitivity column has a norm below 0.01 (a relative
    /// target change of 1 % per unit of its coordinate) cannot be fixed by the data.
    double minSensitivity = 0.01;
};

/// The calibration's constants.
inline constexpr CalibrationSettings kCalibrationSettings{};

}  // namespace forkbench
