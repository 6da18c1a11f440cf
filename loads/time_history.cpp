#include "loads/time_history.h"

#include "common/errors.h"
#include "common/file_output.h"
#include "common/message_text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace forkbench {

const Channel* TimeHistory::find(const std::string& name) const {
    for (const auto& c : channels)
        if (c.name == name) return &c;
    return nullptr;
}

const Channel& TimeHistory::get(const std::string& name) const {
    if (const Channel* c = find(name)) return *c;
    std::string list;
    for (const auto& c : channels) list += (list.empty() ? "" : ", ") + c.name;
    throw InputError("no channel named \"" + name + "\" (available: " + list + ")");
}

Channel& TimeHistory::add(const std::string& name, const std::string& unit) {
    channels.push_back(Channel{name, unit, {}});
    return channels.back();
}

SampleRange sampleRangeOf(const TimeHistory& h, double begin_s, double end_s) {
    const double tolerance = 1e-6 * h.sampleStep();
    SampleRange r;
    while (r.first < h.sampleCount() && h.time_s[r.first] < begin_s - tolerance) ++r.first;
    r.end = r.first;
    while (r.end < h.sampleCount() && h.time_s[r.end] <= end_s + tolerance) ++r.end;
    return r;
}

std::size_t samplesPer(const TimeHistory& h, double every_s) {
    return std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(every_s / h.sampleStep())));
}

std::vector<std::size_t> sampleIndicesEvery(const TimeHistory& h, double begin_s, double end_s, double every_s) {
    const SampleRange r = sampleRangeOf(h, begin_s, end_s);
    const std::size_t stride = samplesPer(h, every_s);
    std::vector<std::size_t> out;
    for (std::size_t k = r.first; k < r.end; k += stride) out.push_back(k);
    return out;
}

std::string csvColumnName(const Channel& channel) {
    return channel.unit.empty() ? channel.name : channel.name + " [" + channel.unit + "]";
}

namespace {

void splitHeaderName(const std::string& cell, std::string& name, std::string& unit) {
    const auto open = cell.find(" [");
    if (open != std::string::npos && !cell.empty() && cell.back() == ']') {
        name = cell.substr(0, open);
        unit = cell.substr(open + 2, cell.size() - open - 3);
    } else {
        name = cell;
        unit.clear();
    }
}

std::vector<std::string> splitCells(const std::string& line) {
    std::vector<std::string> cells;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        cells.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return cells;
}

std::string location(const std::string& path, std::size_t line, const std::string& column) {
    return path + ": line " + std::to_string(line) + ", column " + column;
}

/// Spreadsheets saving "CSV UTF-8" put a byte-order mark before the first header cell; it is
/// no part of the name.
void dropByteOrderMark(std::string& line) {
    const std::string bom = "\xEF\xBB\xBF";
    if (line.compare(0, bom.size(), bom) == 0) line.erase(0, bom.size());
}

/// A spreadsheet set to a decimal comma exports with ';' between cells: say so, rather than
/// report a strange first column or cell count.
void rejectSemicolonSeparated(const std::string& path, const std::vector<std::string>& header) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i].find(';') != std::string::npos)
            throw InputError(location(path, 1, std::to_string(i + 1)) + ": the header " +
                             quoteForMessage(header[i]) +
                             " holds ';': the file is semicolon-separated (a spreadsheet export with a decimal "
                             "comma?); forkbench expects commas between cells and decimal points in numbers");
}

}  // namespace

TimeHistory readTimeHistoryCsv(const std::string& path, const CsvReadOptions& options) {
    std::ifstream in(path);
    if (!in) throw InputError(path + ": cannot open file");
    return readTimeHistoryCsv(in, path, options);
}

TimeHistory readTimeHistoryCsv(std::istream& in, const std::string& path, const CsvReadOptions& options) {
    std::string line;
    if (!std::getline(in, line)) throw InputError(path + ": file is empty (expected a header line)");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    dropByteOrderMark(line);

    TimeHistory history;
    const std::vector<std::string> header = splitCells(line);
    rejectSemicolonSeparated(path, header);
    if (header.empty() || header[0] != "time_s")
        throw InputError(location(path, 1, "1") + ": first column must be \"time_s\", got " +
                         quoteForMessage(header.empty() ? "" : header[0]));
    std::set<std::string> seen;
    for (std::size_t i = 1; i < header.size(); ++i) {
        std::string name, unit;
        splitHeaderName(header[i], name, unit);
        if (name.empty())
            throw InputError(location(path, 1, std::to_string(i + 1)) + ": empty column name");
        if (!seen.insert(name).second)
            throw InputError(location(path, 1, std::to_string(i + 1)) + ": duplicate column " + quoteForMessage(name));
        history.add(name, unit.empty() ? options.defaultUnit : unit);
    }

    std::size_t lineNo = 1;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) {
            // A trailing empty line at the end of the file is tolerated; an empty line
            // followed by more data is not.
            if (in.peek() == std::char_traits<char>::eof()) break;
            throw InputError(location(path, lineNo, "1") + ": empty line");
        }
        const std::vector<std::string> cells = splitCells(line);
        if (cells.size() != header.size())
            throw InputError(path + ": line " + std::to_string(lineNo) + ": expected " +
                             std::to_string(header.size()) + " cells, got " + std::to_string(cells.size()));
        for (std::size_t i = 0; i < cells.size(); ++i) {
            const std::string& cell = cells[i];
            const std::string column = header[i];
            if (cell.empty()) throw InputError(location(path, lineNo, column) + ": empty cell");
            double x = 0;
            const char* begin = cell.data();
            const char* end = begin + cell.size();
            const auto result = std::from_chars(begin, end, x);
            if (result.ec != std::errc() || result.ptr != end)
                throw InputError(location(path, lineNo, column) + ": not a number: " + quoteForMessage(cell));
            if (!std::isfinite(x))
                throw InputError(location(path, lineNo, column) + ": value is not finite: " + quoteForMessage(cell));
            if (i == 0) history.time_s.push_back(x);
            else history.channels[i - 1].values.push_back(x);
        }
    }
    const auto& t = history.time_s;
    if (t.size() < 2) throw InputError(path + ": fewer than two data rows");
    const double step = t[1] - t[0];
    if (!(step > 0))
        throw InputError(location(path, 3, "time_s") + ": time is not strictly increasing");
    for (std::size_t k = 1; k < t.size(); ++k) {
        const double dt = t[k] - t[k - 1];
        if (!(dt > 0))
            throw InputError(location(path, k + 2, "time_s") + ": time is not strictly increasing");
        // Compare against the ideal grid so rounding in the file does not accumulate.
        const double ideal = t[0] + static_cast<double>(k) * step;
        if (std::abs(t[k] - ideal) > options.stepTolerance * std::max(1.0, std::abs(ideal)) + 0.01 * step) {
            std::ostringstream msg;
            msg << location(path, k + 2, "time_s") << ": non-uniform time step (" << t[k]
                << " s, expected " << ideal << " s for step " << step << " s)";
            throw InputError(msg.str());
        }
    }
    return history;
}

void writeTimeHistoryCsv(const std::string& path, const TimeHistory& history, bool unitsInHeader) {
    std::string out;
    out.reserve(history.sampleCount() * (history.channels.size() + 1) * 14 + 256);
    out += "time_s";
    for (const auto& c : history.channels) {
        out += ',';
        out += unitsInHeader ? csvColumnName(c) : c.name;
    }
    out += '\n';
    char buf[40];
    for (std::size_t k = 0; k < history.sampleCount(); ++k) {
        auto r = std::to_chars(buf, buf + sizeof buf, history.time_s[k]);
        out.append(buf, r.ptr);
        for (const auto& c : history.channels) {
            out += ',';
            // 9 significant digits: well below any sensor's resolution, and stable.
            r = std::to_chars(buf, buf + sizeof buf, c.values.at(k), std::chars_format::general, 9);
            out.append(buf, r.ptr);
        }
        out += '\n';
    }
    writeFileAtomically(path, out);
}

}  // namespace forkbench
