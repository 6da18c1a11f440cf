#include "diagnosis/diagnosis_data.h"
#include "diagnosis/diagnosis_settings.h"
#include "measurement/run_split.h"
#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {


DiagnosisData makeDiagnosisData(const MeasuredDataset& dataset, double wheelbase_m, double evalRecord_s,
                                double windowEndAfterRear_s) {
    DiagnosisData d;
    d.test = dataset.test;
    d.average = dataset.average;
    const double step = 1.0 / d.test.sample_rate_hz;
    const double recordEnd_s = static_cast<double>(d.test.sampleCount()) * step;
    d.windows = calcFeatureWindows(d.test, wheelbase_m, recordEnd_s);
    d.evalTest = d.test;
    // Nothing after the compared window enters a fit, so without a shorter record asked for
    // the evaluations end there, after the filters' margin (the held-out assessment still
    // simulates the whole record). Rounded up to a sample, so the window keeps its end.
    const double windowEnd_s = d.windows.rearImpact_s + windowEndAfterRear_s;
    const double evalLength_s =
        evalRecord_s > 0
            ? std::round(evalRecord_s * d.test.sample_rate_hz) / d.test.sample_rate_hz
            : std::ceil((windowEnd_s + kDiagnosisSettings.recordEndMargin_s) * d.test.sample_rate_hz - 1e-9) /
                  d.test.sample_rate_hz;
    if (evalLength_s < d.test.record_length_s) d.evalTest.record_length_s = evalLength_s;
    const double begin_s = d.windows.frontImpact_s - kDiagnosisSettings.windowBeginBeforeFront_s;
    const double end_s = std::min(windowEnd_s, d.evalTest.record_length_s - kDiagnosisSettings.recordEndMargin_s);
    if (!(begin_s >= 0 && end_s > d.windows.rearImpact_s + 0.2)) {
        std::ostringstream msg;
        msg << d.test.folder << "/test.json: the diagnosis window [" << begin_s << ", " << end_s
            << "] s needs the record to reach past t_r + 0.25 s = " << d.windows.rearImpact_s + 0.25 << " s";
        throw InputError(msg.str());
    }
    const TimeHistory& avg = d.average;
    const SampleRange window = sampleRangeOf(avg, begin_s, end_s);
    d.begin = window.first;
    d.end = window.end;
    for (const Channel& c : avg.channels) d.channels.push_back(c.name);

    RunSplit split = splitRunsOddEven(dataset, d.windows, "the diagnosis");
    d.runOffsets = std::move(split.offsets);
    d.fitAverage = std::move(split.fitAverage);
    d.heldoutAverage = std::move(split.heldoutAverage);
    d.runs = std::move(split.runs);  // the odd / even pointers stay valid: the vector's buffer moves
    const std::vector<const TimeHistory*>& odd = split.odd;
    const std::vector<const TimeHistory*>& even = split.even;
    d.split = rigBandSplit(d.test.lowpass_hz, d.windows.frontImpact_s, d.evalTest.sampleCount());
    d.fitBands = splitBands(odd, d.split);
    d.heldoutBands = splitBands(even, d.split);
    for (const TimeHistory* r : even) d.heldoutRunBands.push_back(splitBands({r}, d.split));
    for (const TimeHistory* r : even) d.heldoutRuns.push_back(*r);
    d.fitRunCount = static_cast<int>(odd.size());
    return d;
}

namespace {
void checkLength(const DiagnosisData& d, const TimeHistory& s) {
    if (s.sampleCount() < d.end) {
        std::ostringstream msg;
        msg << "diagnosis: the simulated record has " << s.sampleCount() << " samples, the window needs " << d.end;
        throw ComputationError(msg.str());
    }
}
}  // namespace

std::vector<double> channelRmsResidual(const DiagnosisData& d, const TimeHistory& s, const TimeHistory& m) {
    checkLength(d, s);
    std::vector<double> out;
    for (const std::string& name : d.channels) {
        const auto& sv = s.get(name).values;
        const auto& mv = m.get(name).values;
        double sum = 0;
        for (std::size_t k = d.begin; k < d.end; ++k) sum += (sv[k] - mv[k]) * (sv[k] - mv[k]);
        out.push_back(std::sqrt(sum / static_cast<double>(d.end - d.begin)));
    }
    return out;
}

BandSplit modelBands(const DiagnosisData& d, const TimeHistory& simulated) {
    checkLength(d, simulated);
    return splitBands({&simulated}, d.split);
}

std::vector<double> bandResidualChannelRms(const DiagnosisData& d, const BandSplit& model, const BandSplit& measured) {
    return bandSplitChannelRms(model, measured, d.channels, d.begin, d.end);
}

double bandResidualMeanSquare(const DiagnosisData& d, const BandSplit& model, const BandSplit& measured) {
    double sum = 0;
    for (double r : bandResidualChannelRms(d, model, measured)) sum += r * r;
    return sum / static_cast<double>(d.channels.size());
}

double effectiveSampleCount(const DiagnosisData& d, const TimeHistory& s, const TimeHistory& m) {
    checkLength(d, s);
    const std::size_t n = d.end - d.begin;
    double total = 0;
    for (const std::string& name : d.channels) {
        const auto& sv = s.get(name).values;
        const auto& mv = m.get(name).values;
        std::vector<double> r(n);
        double mean = 0;
        for (std::size_t k = 0; k < n; ++k) mean += (r[k] = sv[d.begin + k] - mv[d.begin + k]);
        mean /= static_cast<double>(n);
        double c0 = 0;
        for (double& x : r) {
            x -= mean;
            c0 += x * x;
        }
        if (!(c0 > 0)) continue;
        double length = 1;
        for (std::size_t lag = 1; lag < n / 2; ++lag) {
            double c = 0;
            for (std::size_t k = 0; k + lag < n; ++k) c += r[k] * r[k + lag];
            const double rho = c / c0;
            if (rho <= 0) break;
            length += 2 * rho;
        }
        total += static_cast<double>(n) / length;
    }
    return std::max(total, 1.0);
}

}  // namespace forkbench
