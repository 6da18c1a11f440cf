#pragma once
/// One model of a diagnosis (the base model, or the base plus one extension) and its fit:
/// the few base parameters of the diagnosis together with the extension's own, calibrated
/// by least squares of every channel against the fit data (diagnosis_data.h), with NLopt
/// COBYLA through the calibration's Optimizer, and history.csv / --resume through its
/// EvaluationHistory. Optimiser coordinates (ParameterCoordinate, parameter_map.h, with
/// LinearScaling::QuarterRange): ln(x / x0) / unit for log-scaled parameters,
/// (x - x0) / (unit range / 4) for linear ones, so every coordinate moves by order one
/// (unit 1), except a candidate's warm-started base parameters (unit DiagnosisSettings::warmBaseUnit). The
/// base parameters' names, bounds and scales are the ParameterMap's; the extension's come
/// from the extension catalogue (bench/extensions/model_extension.h).
#include "bench/vehicle_spec.h"
#include "diagnosis/diagnosis_data.h"
#include "calibration/evaluation_cache.h"
#include "calibration/parameter_map.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

namespace forkbench {

struct DiagnosisParameter {
    std::string name;       ///< "contact.front.ground.K" or "<extension>.<key>"
    double initial = 0, lower = 0, upper = 0;  ///< extensions start at their neutral value
    double catalogueDefault = 0;              ///< extensions: the catalogue's typical effect
    bool logScale = true;
    bool extension = false; ///< an extension parameter (counts as added)
    std::string key;        ///< the extension's key
};

class CandidateModel {
public:
    /// @param base       the vehicle (its own extensions, if any, stay on)
    /// @param baseMap    the base parameters the diagnosis fits (initial values: warm start)
    /// @param warmStart  physical values of baseMap's parameters to start from
    /// @param extension  the extension id, empty for the base model and a control
    /// @param addedFromMap  a control (diagnosis_control.h): the last this many of baseMap's
    ///   parameters count as added, start at `warmStart` with the optimiser unit of an
    ///   extension's parameters, and are screened like them around it
    /// @param warmBase   the base model of a calibrated vehicle: its parameters start at
    ///   calibrated values and take a warm start's unit (DiagnosisSettings::warmBaseUnit)
    /// @throws InputError if the extension does not apply to the vehicle.
    CandidateModel(const VehicleSpec& base, const ParameterMap& baseMap, std::vector<double> warmStart,
                   std::string extension, std::size_t addedFromMap = 0, bool warmBase = false);

    const std::string& extension() const { return extension_; }
    /// "base", the extension's id, or "control_<k>" (progress lines).
    std::string label() const;
    const std::vector<DiagnosisParameter>& parameters() const { return parameters_; }
    std::vector<std::string> names() const;
    int addedParameterCount() const;
    std::vector<double> initialPhysical() const;
    std::vector<double> toPhysical(const std::vector<double>& z) const;
    std::vector<double> toOptimiser(const std::vector<double>& x) const;
    /// The parameters' bounds in optimiser coordinates.
    std::vector<double> lowerBounds() const;
    std::vector<double> upperBounds() const;
    /// Each parameter's optimiser coordinate (origin: its initial value).
    const std::vector<ParameterCoordinate>& coordinates() const { return coordinates_; }
    /// The base vehicle with the values written in and the extension switched on.
    VehicleSpec vehicle(const std::vector<double>& physical) const;
    /// The extension setting for these values (id empty for the base model).
    ExtensionSetting setting(const std::vector<double>& physical) const;
    const ParameterMap& baseMap() const { return baseMap_; }
    /// The constructor's arguments but the vehicle, as JSON (the base parameters with their
    /// bounds as absolute values): a worker rank builds the same model from them and the
    /// diagnosis's inputs (remote_candidate_evaluation.h).
    nlohmann::json recipe() const;

private:
    VehicleSpec base_;
    const ParameterMap& baseMap_;
    std::string extension_;
    std::vector<double> warmStart_;
    std::size_t addedFromMap_ = 0;
    bool warmBase_ = false;
    std::vector<DiagnosisParameter> parameters_;
    std::vector<ParameterCoordinate> coordinates_;
};

struct CandidateFitOptions {
    int maxEvaluations = 30;
    double initialStep = 0.5;
    double xTolerance = 1e-3;
    bool resume = false;
    /// After the fit, a second COBYLA run of this many evaluations from its best point with
    /// the first step of a warm start (1 % in ln K): the base model's fit, which starts at
    /// the vehicle file's values with the full step, so that every candidate is compared
    /// with a base model at the floor of its valley, not credited for finishing its fit.
    int polishEvaluations = 0;
    /// Integrator steps one evaluation may take (0: no limit); beyond it the evaluation
    /// fails like a diverged one, so a candidate driven into chatter cannot hold up the run.
    long stepBudget = 0;
    std::string historyFile;
    std::function<void(const std::string&)> progress;
};

struct CandidateFit {
    std::vector<double> physical;  ///< the best point
    double fitMeanSquare = 0;      ///< against the fit average, (m/s^2)^2
    int evaluations = 0, simulated = 0, reused = 0, failed = 0;
    long steps = 0;
    long maxEvaluationSteps = 0;   ///< of one successful evaluation
    std::string status;
};

/// The screening before the local fit, in optimiser coordinates; the local fit starts
/// from its best point. The candidate starts neutral (the base model's fit, z = 0), but a
/// local optimiser from there cannot find an effect whose size lies decades away (a
/// bending mode at 40 Hz, play of 1 mm). So the design spans two base starts: the warm
/// start (the base fit) and the truck's nominal values (the vehicle file's). The warm
/// start's base values were bent to make up for the missing effect, and the residual is
/// sharp in them (the contact stiffness sets when a lifted axle lands), so an effect can
/// fit worse than none at the warm start's stiffness and far better at the nominal one
/// (a soft battery: 0.59 vs 0.32 at the base fit's, 0.15 at the file's, (m/s^2)^2). At
/// each base start: the extension neutral, at the catalogue's typical effect, and that
/// typical effect with each added parameter alone moved to 1/8, 1/4, 3/8, 5/8, 3/4 and 7/8
/// of its range (DiagnosisSettings::screeningLevels; log-scaled ones geometrically). Around the typical
/// effect, not the neutral point: from neutral, some parameters do nothing (play does not
/// matter to a battery held by friction). Why so dense: where a parameter sets when a body
/// lands, its valley is a tenth to a sixth of the range wide, and a local fit started
/// outside it does not cross the ridge. Two measured cases (mean square residual): the
/// obstacle contact's full-damping depth (0.1..20 mm) at 2.7 mm (5/8) fits 6 % better than
/// at the file's 1 mm, at 0.7 mm (3/8) and 10 mm (7/8) worse; a battery flange (1e6..1e9
/// N/m) of 5.6e6 N/m (1/4) fits six times better than a rigid battery, at 2.4e6 (1/8) and
/// 1.3e7 (3/8) it leaves 15 and 2.6 times as much. The middle is left out for the
/// evaluations it costs (the typical effect is another level in the inner half for most
/// parameters).
/// 4 + 12k points for k added parameters, the first z = 0; the base model's design is
/// that one point.
std::vector<std::vector<double>> screeningDesign(const CandidateModel& model);

/// Simulates one point on data.evalTest (no modes); ComputationError (also an exhausted
/// step budget, 0: none) -> ok = false.
Evaluation evaluateCandidate(const CandidateModel& model, const DiagnosisData& data,
                             const std::vector<double>& physical, long stepBudget = 0);

/// Calibrates the model on the fit data. Deterministic (serial within one model).
/// @throws ComputationError if no evaluation succeeded.
CandidateFit fitCandidate(const CandidateModel& model, const DiagnosisData& data, const CandidateFitOptions& options);

}  // namespace forkbench
