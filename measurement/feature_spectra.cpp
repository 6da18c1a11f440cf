#include "measurement/feature_spectra.h"

#include "common/errors.h"

#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

double sampleRate(const TimeHistory& h) {
    const double step = h.sampleStep();
    if (!(step > 0)) throw InputError("spectra: the time history has fewer than two samples");
    return 1.0 / step;
}

std::size_t segmentSamples(double segment_s, double fs, std::size_t available) {
    const auto n = static_cast<std::size_t>(std::lround(segment_s * fs));
    if (!(segment_s > 0) || n < 2) {
        std::ostringstream msg;
        msg << "spectra: segment " << segment_s << " s holds fewer than 2 samples at " << fs << " Hz";
        throw InputError(msg.str());
    }
    return std::min(n, available);
}

}  // namespace

Psd calcChannelPsd(const TimeHistory& history, const std::string& channel, double begin_s, double end_s,
                   double segment_s) {
    const double fs = sampleRate(history);
    const std::vector<double>& x = history.get(channel).values;
    const double eps = 1e-6 / fs;
    std::vector<double> window;
    for (std::size_t k = 0; k < x.size(); ++k)
        if (history.time_s[k] >= begin_s - eps && history.time_s[k] < end_s - eps) window.push_back(x[k]);
    if (window.size() < 2) {
        std::ostringstream msg;
        msg << "spectra: window [" << begin_s << ", " << end_s << ") s of " << channel << " holds fewer than 2 samples";
        throw InputError(msg.str());
    }
    WelchOptions options;
    options.segmentLength = segmentSamples(segment_s, fs, window.size());
    return calcWelchPsd(window, fs, options);
}

Spectrogram calcChannelSpectrogram(const TimeHistory& history, const std::string& channel, double segment_s,
                                   double overlapFraction) {
    const double fs = sampleRate(history);
    const std::vector<double>& x = history.get(channel).values;
    WelchOptions options;
    options.segmentLength = segmentSamples(segment_s, fs, x.size());
    options.overlapFraction = overlapFraction;
    return calcSpectrogram(x, fs, options, history.time_s.front());
}

}  // namespace forkbench
