#pragma once
/// The optimisers' BatchEvaluator for a calibration: maps optimiser coordinates to physical
/// values, answers points already in history.csv from it, simulates the others on up to
/// `jobs` threads, appends each to history.csv as it finishes and reports progress.
/// Every distinct point gets its (stream, step) at request time, in batch order, so the
/// numbering does not depend on which thread finishes first. history.csv keeps no residual
/// vectors, so the record objective's points are simulated again on --resume.
/// Under mpirun the points go to the worker ranks (remote_evaluation.h), as many at once as
/// they have threads, and come back bit for bit as a local evaluation would give them.
#include "calibration/evaluation_cache.h"
#include "calibration/least_squares.h"
#include "calibration/objective.h"
#include "calibration/optimizer.h"
#include "common/stopwatch.h"

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace forkbench {

class CalibrationEvaluator {
public:
    using Progress = std::function<void(const std::string&)>;

    /// `remoteContext`: the task context that rebuilds `problem` on a worker rank
    /// (calibrationTaskContext); empty: every point is simulated in this process.
    CalibrationEvaluator(const CalibrationProblem& problem, EvaluationHistory& history, int jobs, Progress progress,
                         std::string remoteContext = {});

    /// The BatchEvaluator contract (optimizer.h); thread-safe.
    std::vector<PointValue> evaluate(int stream, const std::vector<std::vector<double>>& z);
    BatchEvaluator batchEvaluator();
    /// The same points as residual vectors (the record objective's least squares, stream 0).
    ResidualBatchEvaluator residualEvaluator();

    /// Every distinct point this run asked for, in (stream, step) order.
    std::vector<HistoryRow> points() const;
    /// The best of points() by isBetter (ties: the earlier one). @throws ComputationError if none.
    HistoryRow best() const;
    int simulated() const;   ///< simulations run by this process
    int reused() const;      ///< points answered from history.csv
    long integratorSteps() const;

private:
    void report(const HistoryRow& row, bool fromHistory);
    /// Here, or on a worker rank when there are any.
    Evaluation evaluatePoint(const std::vector<double>& physical) const;

    const CalibrationProblem& problem_;
    EvaluationHistory& history_;
    int jobs_;
    Progress progress_;
    std::string remoteContext_;
    Stopwatch clock_;  ///< since construction, for the progress lines
    mutable std::mutex mutex_;
    std::map<int, long> nextStep_;
    std::map<std::vector<double>, HistoryRow> points_;  ///< by physical values
    int simulated_ = 0, reused_ = 0, failed_ = 0;
    long steps_ = 0;
    bool hasBest_ = false;
    HistoryRow best_;
};

PointValue toPointValue(const Evaluation& e);

}  // namespace forkbench
