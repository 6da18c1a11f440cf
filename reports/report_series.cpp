#include "reports/report_series.h"

#include "measurement/feature_spectra.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"
#include "loads/butterworth.h"
#include "loads/fir_filter.h"

#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

/// A CSV cell: the number, or empty when it is not available (NaN).
std::string cell(double x) { return std::isfinite(x) ? formatNumber(x) : std::string(); }

Psd recordPsd(const TimeHistory& h, const std::string& channel, const FeatureWindows& w) {
    return calcChannelPsd(h, channel, w.frontImpact_s, w.recordEnd_s, w.recordEnd_s - w.frontImpact_s);
}

}  // namespace

BandpassedHubs calcBandpassedHubs(const TimeHistory& history, const std::vector<std::string>& hubs,
                                  const PitchIdentification& band, double begin_s) {
    BandpassedHubs out;
    out.centre_hz = band.bandCentre_hz;
    out.bandwidth_hz = band.bandWidth_hz;
    out.transition_hz = band.bandTransition_hz;
    const double fs = 1.0 / history.sampleStep();
    const auto factor = static_cast<std::size_t>(std::max(1.0, std::round(fs / band.analysisRate_hz)));
    const double rate = fs / static_cast<double>(factor);
    std::size_t first = 0;
    while (first < history.sampleCount() && history.time_s[first] < begin_s) ++first;
    first -= first % factor;
    for (std::size_t k = first; k < history.sampleCount(); k += factor) out.hubs.time_s.push_back(history.time_s[k]);
    for (const std::string& name : hubs) {
        const std::vector<double>& x = history.get(name).values;
        const std::vector<double> smooth = factor > 1 ? lowpassZeroPhase(x, fs, 0.25 * rate, 4) : x;
        std::vector<double> reduced;
        for (std::size_t k = 0; k < smooth.size(); k += factor) reduced.push_back(smooth[k]);
        const std::vector<double> filtered =
            bandpassZeroPhase(reduced, rate, band.bandCentre_hz, band.bandWidth_hz, band.bandTransition_hz);
        Channel& c = out.hubs.add(name, "m/s^2");
        c.values.assign(filtered.begin() + static_cast<std::ptrdiff_t>(first / factor), filtered.end());
        c.values.resize(out.hubs.time_s.size());
    }
    return out;
}

ReportSeries calcReportSeries(const ReportInputs& in, const ReportAnalysis& a, const ReportSeriesSettings& s) {
    ReportSeries out;
    const TestDefinition& test = in.dataset.test;
    const std::string& ref = test.reference_channel;
    out.referenceChannel = ref;
    out.psdMeasured = recordPsd(in.dataset.average, ref, a.measured.windows);
    out.psdInitial = recordPsd(in.initial.channels, ref, a.initial.windows);
    if (in.calibrated) out.psdCalibrated = recordPsd(in.calibrated->channels, ref, a.calibrated->windows);
    out.spectrogramMeasured =
        calcChannelSpectrogram(in.dataset.average, ref, s.spectrogramSegment_s, s.spectrogramOverlap);
    out.spectrogramInitial =
        calcChannelSpectrogram(in.initial.channels, ref, s.spectrogramSegment_s, s.spectrogramOverlap);
    if (in.calibrated)
        out.spectrogramCalibrated =
            calcChannelSpectrogram(in.calibrated->channels, ref, s.spectrogramSegment_s, s.spectrogramOverlap);
    const std::vector<std::string> hubs = TestDefinition::verticalChannels(test.hubSensors());
    if (a.measured.pitch) {
        const double begin = a.measured.windows.frontImpact_s - s.bandpassLead_s;
        out.bandpassMeasured = calcBandpassedHubs(in.dataset.average, hubs, *a.measured.pitch, begin);
        out.bandpassInitial = calcBandpassedHubs(in.initial.channels, hubs, *a.measured.pitch, begin);
        if (in.calibrated)
            out.bandpassCalibrated = calcBandpassedHubs(in.calibrated->channels, hubs, *a.measured.pitch, begin);
    }
    return out;
}

void writeReportData(const std::string& folder, const ReportAnalysis& a, const ReportSeries& s,
                     const ReportSeriesSettings& settings) {
    makeDirectories(folder);
    {
        std::ostringstream csv;
        csv << "feature,unit,measured,simulated,simulated_error_pct,calibrated,calibrated_error_pct,tolerance_pct\n";
        for (const auto& f : a.features)
            csv << f.name << "," << f.unit << "," << cell(f.measured) << "," << cell(f.initial) << ","
                << cell(f.initialError_pct()) << "," << cell(f.calibrated) << "," << cell(f.calibratedError_pct())
                << "," << cell(f.tolerance_pct) << "\n";
        writeFileAtomically(folder + "/features.csv", csv.str());
    }
    {
        std::ostringstream csv;
        csv << "frequency_hz,measured [(m/s^2)^2/Hz],simulated [(m/s^2)^2/Hz]";
        if (s.psdCalibrated) csv << ",calibrated [(m/s^2)^2/Hz]";
        csv << "\n";
        const std::size_t n = std::min(s.psdMeasured.frequency_hz.size(), s.psdInitial.frequency_hz.size());
        for (std::size_t k = 0; k < n; ++k) {
            csv << formatNumber(s.psdMeasured.frequency_hz[k]) << "," << formatNumber(s.psdMeasured.density[k]) << ","
                << formatNumber(s.psdInitial.density[k]);
            if (s.psdCalibrated)
                csv << "," << cell(k < s.psdCalibrated->density.size() ? s.psdCalibrated->density[k] : NAN);
            csv << "\n";
        }
        writeFileAtomically(folder + "/psd_" + s.referenceChannel + ".csv", csv.str());
    }
    {
        std::ostringstream csv;
        csv << "source,time_s,frequency_hz,density [(m/s^2)^2/Hz]\n";
        std::vector<std::pair<const char*, const Spectrogram*>> sources{{"measured", &s.spectrogramMeasured},
                                                                          {"simulated", &s.spectrogramInitial}};
        if (s.spectrogramCalibrated) sources.emplace_back("calibrated", &*s.spectrogramCalibrated);
        for (const auto& [name, sg] : sources)
            for (std::size_t i = 0; i < sg->time_s.size(); ++i)
                for (std::size_t k = 0; k < sg->frequency_hz.size() && sg->frequency_hz[k] <= settings.spectrogramMax_hz + 1e-9; ++k)
                    csv << name << "," << formatNumber(sg->time_s[i]) << "," << formatNumber(sg->frequency_hz[k])
                        << "," << formatNumber(sg->density[i][k]) << "\n";
        writeFileAtomically(folder + "/spectrogram_" + s.referenceChannel + ".csv", csv.str());
    }
    if (s.bandpassMeasured && s.bandpassInitial) {
        TimeHistory both;
        both.time_s = s.bandpassMeasured->hubs.time_s;
        for (const auto& c : s.bandpassMeasured->hubs.channels) both.add("measured_" + c.name, c.unit).values = c.values;
        for (const auto& c : s.bandpassInitial->hubs.channels)
            if (c.values.size() == both.time_s.size()) both.add("simulated_" + c.name, c.unit).values = c.values;
        if (s.bandpassCalibrated)
            for (const auto& c : s.bandpassCalibrated->hubs.channels)
                if (c.values.size() == both.time_s.size()) both.add("calibrated_" + c.name, c.unit).values = c.values;
        writeTimeHistoryCsv(folder + "/bandpass_hubs.csv", both, true);
    }
}

}  // namespace forkbench
