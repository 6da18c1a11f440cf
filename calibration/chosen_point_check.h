#pragma once
/// The step of a calibration after the optimiser (calibration_run.h): the chosen point
/// re-simulated on the whole record (the published acceptance is judged there), and the
/// finite differences around it from which identifiability.h tells which parameters the
/// data can fix.
#include "calibration/calibration_spec.h"
#include "calibration/identifiability.h"
#include "calibration/objective.h"
#include "calibration/parameter_map.h"

#include <optional>
#include <string>
#include <vector>

namespace forkbench {

/// One simulation outside the optimiser; a ComputationError gives ok = false.
struct PointSimulation {
    bool ok = false;
    std::string failure;
    TargetValues targets;
    std::vector<double> residuals;  ///< CalibrationProblem::signalResiduals
    long steps = 0;
    TimeHistory channels;           ///< the simulated record (whole-record runs only)
    RecordFeatures features;        ///< its pk1, pk2 and body lines (whole-record runs only)
};

PointSimulation simulatePoint(const CalibrationProblem& problem, const std::vector<double>& physical, bool whole);

/// The simulations at the chosen point, run on up to `jobs` threads: the whole record, the
/// short record, and the short record with each optimiser coordinate moved by the
/// finite-difference step h (forward; backward where the upper bound is nearer than h).
struct ChosenPointRuns {
    PointSimulation whole;
    PointSimulation base;                ///< short record at the chosen point
    std::vector<PointSimulation> moved;  ///< short record, one per parameter
    std::vector<double> steps;           ///< the signed step of each, in optimiser coordinates
    long integratorSteps() const;
};

ChosenPointRuns simulateAroundChosenPoint(const CalibrationProblem& problem, const std::vector<double>& chosen,
                                          double h, int jobs);

/// The normalised Jacobians of the published targets (ln pk1, ln pk2, ln pitch) and of the
/// signal residuals, and what each lets the data fix.
struct ChosenPointIdentifiability {
    std::vector<std::vector<double>> published;  ///< 3 x n (zero columns where a run failed)
    IdentifiabilityReport publishedReport;
    std::optional<IdentifiabilityReport> signalReport;  ///< absent if the base run failed
    std::vector<std::string> warnings;                 ///< the runs that failed
};

ChosenPointIdentifiability analyseChosenPoint(const ChosenPointRuns& runs, const ParameterMap& map,
                                              const CalibrationSpec& spec);

}  // namespace forkbench
