#pragma once
/// One model of a diagnosis (the base model, or the base plus one extension) and its fit:
/// the few base parameters of the diagnosis together with the extension's own, calibrated
/// by least squares of every channel against the fit data (diagnosis_data.h), with NLopt
/// COBYLA through the calibration's Optimizer, and history.csv / --resume through its
/// EvaluationHistory. Optimiser coordinates: ln(x / x0) for log-scaled parameters,
/// (x - x0) / (range / 4) for linear ones, so every coordinate moves by order one.
#include "bench/vehicle_spec.h"
#include "calibration/diagnosis_data.h"
#include "calibration/evaluation_cache.h"
#include "calibration/parameter_map.h"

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
    /// @param extension  the extension id, empty for the base model
    /// @throws InputError if the extension does not apply to the vehicle.
    CandidateModel(const VehicleSpec& base, const ParameterMap& baseMap, std::vector<double> warmStart,
                   std::string extension);

    const std::string& extension() const { return extension_; }
    const std::vector<DiagnosisParameter>& parameters() const { return parameters_; }
    std::vector<std::string> names() const;
    int addedParameterCount() const;
    std::vector<double> initialPhysical() const;
    std::vector<double> toPhysical(const std::vector<double>& z) const;
    std::vector<double> toOptimiser(const std::vector<double>& x) const;
    /// The base vehicle with the values written in and the extension switched on.
    VehicleSpec vehicle(const std::vector<double>& physical) const;
    /// The extension setting for these values (id empty for the base model).
    ExtensionSetting setting(const std::vector<double>& physical) const;
    const ParameterMap& baseMap() const { return baseMap_; }

private:
    VehicleSpec base_;
    const ParameterMap& baseMap_;
    std::string extension_;
    std::vector<DiagnosisParameter> parameters_;
};

struct CandidateFitOptions {
    int maxEvaluations = 30;
    double initialStep = 0.5;
    double xTolerance = 1e-3;
    bool resume = false;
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

/// Simulates one point on data.evalTest (no modes); ComputationError (also an exhausted
/// step budget, 0: none) -> ok = false.
Evaluation evaluateCandidate(const CandidateModel& model, const DiagnosisData& data,
                             const std::vector<double>& physical, long stepBudget = 0);

/// Calibrates the model on the fit data. Deterministic (serial within one model).
/// @throws ComputationError if no evaluation succeeded.
CandidateFit fitCandidate(const CandidateModel& model, const DiagnosisData& data, const CandidateFitOptions& options);

}  // namespace forkbench
