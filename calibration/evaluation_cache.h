#pragma once
/// history.csv: one row per finished evaluation, appended whole and fsynced as it finishes,
/// and the cache that makes `--resume` repeat no finished evaluation.
///
/// Every optimiser here is deterministic, so a resumed run replays the same sequence of
/// points; a point already in history.csv is answered from the file (its values were
/// printed round-trip exact) instead of simulated again. Rows are keyed by the exact
/// parameter values. A torn last line (a kill during the write) is dropped on resume.
/// At the end of a run the file is rewritten atomically in (stream, step) order, so it is
/// the same whatever --jobs was and however the run was interrupted.
///
/// Columns: stream, step (the evaluation's place in the optimiser's sequence: stream 0 is
/// the main sequence, stream s > 0 the s-th MLSL local search), status (ok | failed),
/// objective, feasible, c_pitch, c_pk2, c_pk1 (the optimiser's constraints, <= 0 feasible;
/// c_pk1 only for the signal objective, nan otherwise),
/// pk1_mps2, pk2_mps2, pitch_hz, signal_residual, steps (integrator steps), one column per
/// parameter (physical value), message (why a simulation failed; commas replaced).
#include "calibration/objective.h"

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace forkbench {

struct HistoryRow {
    int stream = 0;
    long step = 0;
    std::vector<double> physical;
    Evaluation evaluation;
};

class EvaluationHistory {
public:
    /// Without `resume` the file is started anew (header only). With `resume` its rows are
    /// read; a missing file starts anew. @throws InputError (file, line) when the header
    /// does not match the parameters or a row is malformed.
    /// `constraintCount`: how many of c_pitch, c_pk2, c_pk1 the optimiser sees (2 or 3).
    EvaluationHistory(std::string path, std::vector<std::string> parameterNames, bool resume,
                      int constraintCount = 2);

    /// The row for exactly these values, if one finished before. Thread-safe.
    std::optional<HistoryRow> find(const std::vector<double>& physical) const;
    /// Appends the row durably (whole line, fsync) and caches it. Thread-safe.
    void append(const HistoryRow& row);
    /// Rewrites the file atomically with the rows in (stream, step) order.
    void rewriteSorted() const;

    std::size_t resumedRows() const { return resumed_; }
    std::size_t size() const;
    const std::string& path() const { return path_; }

    std::string header() const;
    std::string formatRow(const HistoryRow& row) const;
    /// @throws InputError naming the file and line.
    HistoryRow parseRow(const std::string& line, std::size_t lineNumber) const;

private:
    static std::string key(const std::vector<double>& physical);

    std::string path_;
    std::vector<std::string> names_;
    int constraintCount_ = 2;
    std::map<std::string, HistoryRow> rows_;
    std::size_t resumed_ = 0;
    mutable std::mutex mutex_;
};

/// 64-bit FNV-1a of a text (the resume fingerprint of a run's inputs).
std::uint64_t fingerprint(const std::string& text);
/// The same as 16 hexadecimal digits, as resume.json and a campaign's result.json keep it.
std::string fingerprintText(const std::string& text);

}  // namespace forkbench
