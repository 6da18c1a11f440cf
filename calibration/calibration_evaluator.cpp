#include "calibration/calibration_evaluator.h"

#include "common/errors.h"
#include "calibration/remote_evaluation.h"
#include "common/byte_message.h"
#include "common/parallel_for.h"
#include "common/remote_work.h"

#include <algorithm>
#include <cstdio>

namespace forkbench {

PointValue toPointValue(const Evaluation& e) { return {e.objective, e.constraints}; }

CalibrationEvaluator::CalibrationEvaluator(const CalibrationProblem& problem, EvaluationHistory& history, int jobs,
                                           Progress progress, std::string remoteContext)
    : problem_(problem),
      history_(history),
      jobs_(std::max(1, jobs)),
      progress_(std::move(progress)),
      remoteContext_(std::move(remoteContext)) {}

Evaluation CalibrationEvaluator::evaluatePoint(const std::vector<double>& physical) const {
    RemoteWork* remote = remoteContext_.empty() ? nullptr : RemoteWork::active();
    if (!remote) return problem_.evaluate(physical);
    return decodeEvaluation(remote->call(kCalibrationEvaluationTask, remoteContext_, ByteWriter().put(physical).release()));
}

BatchEvaluator CalibrationEvaluator::batchEvaluator() {
    return [this](int stream, const std::vector<std::vector<double>>& z) { return evaluate(stream, z); };
}

ResidualBatchEvaluator CalibrationEvaluator::residualEvaluator() {
    return [this](const std::vector<std::vector<double>>& z) {
        evaluate(0, z);
        std::vector<ResidualValue> out;
        std::lock_guard<std::mutex> lock(mutex_);
        for (const auto& zi : z) {
            const Evaluation& e = points_.at(problem_.map().toPhysical(zi)).evaluation;
            out.push_back({e.ok, e.residuals});
        }
        return out;
    };
}

std::vector<PointValue> CalibrationEvaluator::evaluate(int stream, const std::vector<std::vector<double>>& z) {
    std::vector<std::vector<double>> physical;
    for (const auto& zi : z) physical.push_back(problem_.map().toPhysical(zi));
    // Claim a (stream, step) for every point new to this run; find the ones history.csv has.
    std::vector<std::size_t> toSimulate;
    std::vector<HistoryRow> pending(z.size());
    {
        std::lock_guard<std::mutex> lock(mutex_);
        for (std::size_t i = 0; i < z.size(); ++i) {
            if (points_.count(physical[i])) continue;
            bool claimedEarlierInBatch = false;
            for (std::size_t k : toSimulate) claimedEarlierInBatch = claimedEarlierInBatch || physical[k] == physical[i];
            if (claimedEarlierInBatch) continue;
            const bool historyServes = problem_.kind() != ObjectiveKind::Record;
            if (auto row = historyServes ? history_.find(physical[i]) : std::nullopt) {
                ++reused_;
                ++nextStep_[stream];
                points_.emplace(physical[i], *row);
                if (!hasBest_ || isBetter(toPointValue(row->evaluation), toPointValue(best_.evaluation))) {
                    best_ = *row;
                    hasBest_ = true;
                }
                report(*row, true);
                continue;
            }
            pending[i].stream = stream;
            pending[i].step = nextStep_[stream]++;
            pending[i].physical = physical[i];
            toSimulate.push_back(i);
        }
    }
    // Simulate the new points on up to jobs_ threads, or on every worker rank's threads.
    parallelFor(toSimulate.size(), remoteContext_.empty() ? jobs_ : simulationThreads(jobs_), [&](std::size_t k) {
        HistoryRow& row = pending[toSimulate[k]];
        row.evaluation = evaluatePoint(row.physical);
        std::lock_guard<std::mutex> lock(mutex_);
        history_.append(row);
        ++simulated_;
        steps_ += row.evaluation.steps;
        if (!row.evaluation.ok) ++failed_;
        points_.emplace(row.physical, row);
        if (!hasBest_ || isBetter(toPointValue(row.evaluation), toPointValue(best_.evaluation)) ||
            (!isBetter(toPointValue(best_.evaluation), toPointValue(row.evaluation)) &&
             std::make_pair(row.stream, row.step) < std::make_pair(best_.stream, best_.step))) {
            best_ = row;
            hasBest_ = true;
        }
        report(row, false);
    });

    std::vector<PointValue> out;
    std::lock_guard<std::mutex> lock(mutex_);
    for (const auto& x : physical) out.push_back(toPointValue(points_.at(x).evaluation));
    return out;
}

void CalibrationEvaluator::report(const HistoryRow& row, bool fromHistory) {
    if (!progress_) return;
    const double elapsed = clock_.elapsed_s();
    const Evaluation& e = row.evaluation;
    char text[400];
    std::snprintf(text, sizeof text,
                  "evaluation %zu (stream %d step %ld)%s: objective %.4g %s | best %.4g %s | %d failed | %.1f s",
                  points_.size(), row.stream, row.step, fromHistory ? " from history.csv" : "", e.objective,
                  !e.ok ? "FAILED" : e.feasible() ? "feasible" : "infeasible", best_.evaluation.objective,
                  best_.evaluation.feasible() ? "feasible" : "infeasible", failed_, elapsed);
    progress_(text);
}

std::vector<HistoryRow> CalibrationEvaluator::points() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<HistoryRow> rows;
    for (const auto& kv : points_) rows.push_back(kv.second);
    std::sort(rows.begin(), rows.end(), [](const HistoryRow& a, const HistoryRow& b) {
        return a.stream != b.stream ? a.stream < b.stream : a.step < b.step;
    });
    return rows;
}

HistoryRow CalibrationEvaluator::best() const {
    const std::vector<HistoryRow> rows = points();
    if (rows.empty()) throw ComputationError("calibration: no evaluation finished");
    const HistoryRow* best = &rows[0];
    for (const auto& r : rows)
        if (isBetter(toPointValue(r.evaluation), toPointValue(best->evaluation))) best = &r;
    return *best;
}

int CalibrationEvaluator::simulated() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return simulated_;
}
int CalibrationEvaluator::reused() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return reused_;
}
long CalibrationEvaluator::integratorSteps() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return steps_;
}

}  // namespace forkbench
