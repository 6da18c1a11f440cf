#pragma once
/// The calibration spec: a JSON file a user edits (data/calibration/published.json is the
/// default). It names the unknowns with their bounds and scaling, the published tolerances,
/// the optimiser settings and the window of the whole-signal objective. Unknown keys are
/// errors (they are typos); every error names the file, the field and the value.
///
/// Parameter names (the study's homologous rule: one value per axle):
///   contact.<axle>.<ground|obstacle>.<term>            a term of that contact's laws:
///       IMPACT normal law  K | Cmax | m | dmax
///       TMeasy normal law  a1 | a2 | d                  (Fz = a1 dz + a2 dz^2 + d ddz/dt)
///       LuGre friction     sigma0 | sigma1 | sigma2 | vs
///     or a law-following alias: stiffness (K, or a1 on TMeasy), damping (Cmax, or d), so
///     one spec calibrates a vehicle on either normal law. A term of a law the contact does
///     not use is an error naming the law it uses.
///   hub.<axle>.<Ktx|Kty|Ktz|Ctx|Cty|Ctz|Krx|Kry|Krz|Crx|Cry|Crz>
///                                                      the hub bushings of every wheel
///                                                      station on that axle
///   mass.<body>.<part>.<x|z>                           the part's centre in the vehicle
///     frame [m] (a mesh part: its mesh_position_m moves by as much); the vehicle's
///     mass_balance re-solves its two parts' masses for every value. Linear scale only; its
///     optimiser unit is a quarter of the bound range, so a value of 0 is fine.
///   mass.<body>.<Ixx_scale|Iyy_scale>                  a factor on the body's central roll
///     (pitch) inertia after assembly (bench/mass_balance.h); initial value the file's
///     (default 1).
/// Bounds per side: absolute ("lower", "upper") or relative to the vehicle file's value
/// ("lower_factor", "upper_factor"), not both. A position takes absolute bounds or offsets
/// from the file's value ("lower_offset", "upper_offset"), never factors (a factor of a
/// coordinate depends on where the origin lies); offsets are for positions only. The
/// defaults of the settings below, with their reasons: calibration_settings.h.
#include "calibration/calibration_settings.h"

#include <cstdint>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

enum class ParameterScale { Log, Linear };

struct ParameterSpec {
    std::string name;
    std::string field;                  ///< "parameters[3]" for messages
    std::optional<double> lower, upper;              ///< absolute bounds
    std::optional<double> lowerFactor, upperFactor;  ///< relative to the initial value
    std::optional<double> lowerOffset, upperOffset;  ///< added to the initial value (positions)
    ParameterScale scale = ParameterScale::Log;      ///< linear for positions
};

/// The published acceptance tolerances (the study: pk1 +-10 %, pk2 +-10 %, pitch +-5 %).
struct TargetTolerances {
    double pk1_pct = kCalibrationSettings.pk1Tolerance_pct;
    double pk2_pct = kCalibrationSettings.pk2Tolerance_pct;
    double pitch_pct = kCalibrationSettings.pitchTolerance_pct;
};

struct OptimiserSpec {
    /// Tolerances the optimiser's constraints use: tighter than the published ones, so
    /// the answer does not sit on the acceptance boundary.
    double pk2ConstraintTolerance_pct = kCalibrationSettings.pk2ConstraintTolerance_pct;
    double pitchConstraintTolerance_pct = kCalibrationSettings.pitchConstraintTolerance_pct;
    double pk1ConstraintTolerance_pct = kCalibrationSettings.pk1ConstraintTolerance_pct;  ///< signal objective
    int maxEvaluations = kCalibrationSettings.maxEvaluations;
    /// Initial step (COBYLA's rhobeg, ISRES/MLSL scales) in optimiser coordinates:
    /// ln(x / x0) for log scaling, (x - x0) / |x0| for linear.
    double initialStep = kCalibrationSettings.initialStep;
    /// Stop when a step in optimiser coordinates is below this.
    double xTolerance = kCalibrationSettings.xTolerance;
    /// Forward-difference step in optimiser coordinates (auglag, ipopt, identifiability).
    double finiteDifferenceStep = kCalibrationSettings.finiteDifferenceStep;
    /// The published objective stops at a feasible point with |pk1 error| at or below this;
    /// 0 disables it and runs to the optimiser's own convergence.
    double stopPk1Error_pct = kCalibrationSettings.stopPk1Error_pct;
    int population = 0;          ///< ISRES; 0: isresPopulationPerUnknown (n + 1)
    int multistartSamples = 0;   ///< MLSL sample points; 0: multistartSamplesPerUnknown (n + 1)
    int multistartStarts = kCalibrationSettings.multistartStarts;  ///< MLSL local searches at most
    std::uint64_t seed = kCalibrationSettings.seed;
};

/// The whole-signal objective: least squares of channels against average.csv on
/// [t_f + beginAfterFrontImpact_s, t_r + endAfterRearImpact_s].
struct SignalObjectiveSpec {
    std::vector<std::string> channels = std::vector<std::string>(std::begin(kCalibrationSettings.signalChannels),
                                                                 std::end(kCalibrationSettings.signalChannels));
    double beginAfterFrontImpact_s = kCalibrationSettings.signalBeginAfterFrontImpact_s;
    double endAfterRearImpact_s = kCalibrationSettings.signalEndAfterRearImpact_s;
};

/// The record objective (record_objective.h): the channels' records low-passed and
/// compared sample by sample on [t_f + b, t_r + e], plus pk1, pk2 and both body lines,
/// fitted on the odd runs' average and judged on the even runs'.
struct RecordObjectiveSpec {
    std::vector<std::string> channels = std::vector<std::string>(std::begin(kCalibrationSettings.signalChannels),
                                                                 std::end(kCalibrationSettings.signalChannels));
    double beginAfterFrontImpact_s = kCalibrationSettings.signalBeginAfterFrontImpact_s;
    double endAfterRearImpact_s = kCalibrationSettings.signalEndAfterRearImpact_s;
    double lowpass_hz = kCalibrationSettings.recordLowpass_hz;
    int lowpassOrder = kCalibrationSettings.recordLowpassOrder;
    double residualStep_s = kCalibrationSettings.recordResidualStep_s;
    double pk1Tolerance_pct = kCalibrationSettings.recordPk1Tolerance_pct;
    double pk2Tolerance_pct = kCalibrationSettings.recordPk2Tolerance_pct;
    double pitchTolerance_pct = kCalibrationSettings.recordPitchTolerance_pct;
    double bounceTolerance_pct = kCalibrationSettings.recordBounceTolerance_pct;
    double recordWeight = kCalibrationSettings.recordWeight;
    double featureWeight = kCalibrationSettings.featureWeight;
    double highBandWeight = kCalibrationSettings.highBandWeight;  ///< 0: no high-band block
    double highBandSplit_hz = kCalibrationSettings.highBandSplit_hz;
    double highBandStep_s = kCalibrationSettings.highBandStep_s;
    bool highBandForeAft = kCalibrationSettings.highBandForeAft;  ///< add the sensors' _ax channels
    int maxIterations = kCalibrationSettings.lmMaxIterations;
    int broydenUpdates = kCalibrationSettings.lmBroydenUpdates;  ///< secant Jacobians per finite-difference one
    double functionTolerance = kCalibrationSettings.lmFunctionTolerance;
    double parameterTolerance = kCalibrationSettings.lmParameterTolerance;
};

struct IdentifiabilitySpec {
    /// A singular value counts towards the rank when at least this fraction of the largest.
    double relativeSingularValue = kCalibrationSettings.relativeSingularValue;
    /// A parameter whose normalised sensitivity column has a norm below this cannot be fixed.
    double minSensitivity = kCalibrationSettings.minSensitivity;
};

struct CalibrationSpec {
    std::string file;
    std::string description;
    std::vector<ParameterSpec> parameters;
    /// Append the vehicle file's "calibration_unknowns" (its mass properties with bounds
    /// from its layout, see appendVehicleUnknowns) to `parameters`.
    bool includeVehicleUnknowns = false;
    TargetTolerances tolerances;
    OptimiserSpec optimiser;
    SignalObjectiveSpec signal;
    RecordObjectiveSpec record;
    IdentifiabilitySpec identifiability;
};

/// @throws InputError naming the file, the field and the value: unknown keys, duplicate
/// parameter names, a name outside the grammar above, bounds given twice or not at all,
/// non-positive factors, lower > upper, factors on a position or offsets elsewhere, log
/// scaling of a position.
CalibrationSpec readCalibrationSpec(const std::string& path);

/// The same from JSON text; `file` names it in messages.
CalibrationSpec readCalibrationSpecText(const std::string& text, const std::string& file);

/// The bundled default, data/calibration/published.json (compiled in, so the executable
/// needs no data folder).
CalibrationSpec readDefaultCalibrationSpec();
/// Its JSON text.
const std::string& defaultCalibrationSpecText();
/// The bundled spec of the record objective, data/calibration/record.json, and its text.
CalibrationSpec readDefaultRecordCalibrationSpec();
const std::string& defaultRecordCalibrationSpecText();

/// Appends the vehicle file's "calibration_unknowns" array (entries as the spec's
/// "parameters", same rules) to spec.parameters when spec.includeVehicleUnknowns; a name the
/// spec already has keeps the spec's entry. Without the array nothing is added.
/// @throws InputError naming the vehicle file and the field.
void appendVehicleUnknowns(CalibrationSpec& spec, const std::string& vehicleFile);

/// The parts of a parameter name: kind "contact" (axle, surface, term), "hub" (axle, term)
/// or "mass" (body, part, term; part empty for an inertia scale).
struct ParameterName {
    std::string kind, axle, surface, term;
    std::string body, part;
    /// A part's position (mass.<body>.<part>.<x|z>): linear, absolute bounds or offsets.
    bool isPosition() const { return kind == "mass" && !part.empty(); }
};

/// @throws InputError (quoting `where`) for a name outside the grammar.
ParameterName parseParameterName(const std::string& name, const std::string& where);

}  // namespace forkbench
