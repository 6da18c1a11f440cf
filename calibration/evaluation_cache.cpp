#include "calibration/evaluation_cache.h"

#include "common/errors.h"
#include "common/file_output.h"
#include "common/message_text.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace forkbench {

namespace {

const char* const kFixedColumns[] = {"stream", "step", "status", "objective", "feasible", "c_pitch", "c_pk2", "c_pk1",
                                     "pk1_mps2", "pk2_mps2", "pitch_hz", "signal_residual", "steps"};
constexpr std::size_t kFixedCount = sizeof(kFixedColumns) / sizeof(kFixedColumns[0]);

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> cells;
    std::string cur;
    for (char c : line) {
        if (c == ',') {
            cells.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    cells.push_back(cur);
    return cells;
}

double parseNumber(const std::string& text, const std::string& where) {
    if (text == "nan") return std::nan("");
    if (text == "inf") return HUGE_VAL;
    if (text == "-inf") return -HUGE_VAL;
    char* end = nullptr;
    const double x = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size()) throw InputError(where + ": \"" + text + "\" is not a number");
    return x;
}

}  // namespace

std::uint64_t fingerprint(const std::string& text) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : text) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

std::string fingerprintText(const std::string& text) {
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(fingerprint(text)));
    return hex;
}

EvaluationHistory::EvaluationHistory(std::string path, std::vector<std::string> parameterNames, bool resume,
                                     int constraintCount)
    : path_(std::move(path)), names_(std::move(parameterNames)), constraintCount_(constraintCount) {
    if (resume && std::filesystem::exists(path_)) {
        std::ifstream in(path_, std::ios::binary);
        if (!in) throw InputError(path_ + ": cannot open for reading");
        std::stringstream buffer;
        buffer << in.rdbuf();
        const std::string text = buffer.str();
        std::vector<std::string> lines;
        std::size_t pos = 0;
        bool torn = false;
        while (pos < text.size()) {
            const std::size_t nl = text.find('\n', pos);
            if (nl == std::string::npos) {
                torn = true;  // a kill while the last line was written
                break;
            }
            lines.push_back(text.substr(pos, nl - pos));
            pos = nl + 1;
        }
        if (lines.empty() || lines[0] != header())
            throw InputError(path_ + ": line 1: the header does not match the calibration's parameters (expected \"" +
                             header() + "\"): remove the file or run without --resume");
        std::string kept = lines[0] + "\n";
        for (std::size_t i = 1; i < lines.size(); ++i) {
            HistoryRow row = parseRow(lines[i], i + 1);
            rows_.emplace(key(row.physical), std::move(row));
            kept += lines[i] + "\n";
        }
        resumed_ = rows_.size();
        if (torn) writeFileAtomically(path_, kept);
        return;
    }
    writeFileAtomically(path_, header() + "\n");
}

std::string EvaluationHistory::key(const std::vector<double>& physical) {
    std::string k;
    for (double x : physical) k += formatNumber(x) + ";";
    return k;
}

std::string EvaluationHistory::header() const {
    std::string h;
    for (const char* c : kFixedColumns) h += std::string(h.empty() ? "" : ",") + c;
    for (const auto& n : names_) h += "," + n;
    return h + ",message";
}

std::string EvaluationHistory::formatRow(const HistoryRow& r) const {
    const Evaluation& e = r.evaluation;
    std::ostringstream out;
    out << r.stream << "," << r.step << "," << (e.ok ? "ok" : "failed") << "," << formatNumber(e.objective) << ","
        << (e.feasible() ? 1 : 0);
    for (std::size_t i = 0; i < 3; ++i)
        out << "," << formatNumber(i < e.constraints.size() ? e.constraints[i] : std::nan(""));
    out << "," << formatNumber(e.values.pk1_mps2) << "," << formatNumber(e.values.pk2_mps2) << ","
        << formatNumber(e.values.pitch_hz) << "," << formatNumber(e.values.signalResidual) << "," << e.steps;
    for (double x : r.physical) out << "," << formatNumber(x);
    out << "," << asCsvCell(e.failure);
    return out.str();
}

HistoryRow EvaluationHistory::parseRow(const std::string& line, std::size_t lineNumber) const {
    const std::string where = path_ + ": line " + std::to_string(lineNumber);
    std::vector<std::string> cells = splitCsv(line);
    const std::size_t expected = kFixedCount + names_.size() + 1;
    if (cells.size() != expected)
        throw InputError(where + ": " + std::to_string(cells.size()) + " cells, expected " + std::to_string(expected));
    HistoryRow r;
    auto num = [&](std::size_t i) { return parseNumber(cells[i], where + ", column " + kFixedColumns[i]); };
    r.stream = static_cast<int>(num(0));
    r.step = static_cast<long>(num(1));
    if (cells[2] != "ok" && cells[2] != "failed")
        throw InputError(where + ", column status: \"" + cells[2] + "\" (expected ok or failed)");
    Evaluation& e = r.evaluation;
    e.ok = cells[2] == "ok";
    e.objective = num(3);
    for (int i = 0; i < constraintCount_; ++i) e.constraints.push_back(num(5 + i));
    e.values.pk1_mps2 = num(8);
    e.values.pk2_mps2 = num(9);
    e.values.pitch_hz = num(10);
    e.values.signalResidual = num(11);
    e.steps = static_cast<long>(num(12));
    for (std::size_t j = 0; j < names_.size(); ++j)
        r.physical.push_back(parseNumber(cells[kFixedCount + j], where + ", column " + names_[j]));
    e.failure = cells.back();
    return r;
}

std::optional<HistoryRow> EvaluationHistory::find(const std::vector<double>& physical) const {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = rows_.find(key(physical));
    if (it == rows_.end()) return std::nullopt;
    return it->second;
}

void EvaluationHistory::append(const HistoryRow& row) {
    const std::string line = formatRow(row);
    std::lock_guard<std::mutex> lock(mutex_);
    appendLineDurably(path_, line);
    rows_.emplace(key(row.physical), row);
}

std::size_t EvaluationHistory::size() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return rows_.size();
}

void EvaluationHistory::rewriteSorted() const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<const HistoryRow*> sorted;
    for (const auto& kv : rows_) sorted.push_back(&kv.second);
    std::sort(sorted.begin(), sorted.end(), [](const HistoryRow* a, const HistoryRow* b) {
        return a->stream != b->stream ? a->stream < b->stream : a->step < b->step;
    });
    std::string text = header() + "\n";
    for (const HistoryRow* r : sorted) text += formatRow(*r) + "\n";
    writeFileAtomically(path_, text);
}

}  // namespace forkbench
