#pragma once
/// The derived series the report plots and writes beside the PDF (report_data/): the PSD and
/// spectrogram of the reference channel (FL_az) and the band-passed hub signals of the mode-phase plot.
#include "loads/spectrum.h"
#include "loads/time_history.h"
#include "reports/report_analysis.h"
#include "reports/report_inputs.h"

#include <optional>
#include <string>

namespace forkbench {

/// Spectral settings. The PSD takes one Hann segment over [t_f, end of record] (the two low
/// lines are about 0.6-0.8 Hz apart: only the longest segment separates them, see
/// calibration/feature_spectra.h); the spectrogram trades resolution for time with 1.5 s
/// segments (0.67 Hz bins) overlapping by 90 %.
struct ReportSeriesSettings {
    double spectrogramSegment_s = 1.5;
    double spectrogramOverlap = 0.9;
    double spectrogramMax_hz = 13.0;
    /// Band-passed hubs are shown from this long before the front impact.
    double bandpassLead_s = 0.25;
};

struct BandpassedHubs {
    TimeHistory hubs;   ///< the hubs' vertical channels (front, then rear) band-passed, at the decimated rate
    double centre_hz = 0, bandwidth_hz = 0, transition_hz = 0;
};

struct ReportSeries {
    Psd psdMeasured, psdInitial;
    std::optional<Psd> psdCalibrated;
    Spectrogram spectrogramMeasured, spectrogramInitial;
    std::optional<Spectrogram> spectrogramCalibrated;
    /// Empty when the measured pitch identification failed (no band to filter with).
    std::optional<BandpassedHubs> bandpassMeasured, bandpassInitial, bandpassCalibrated;
    std::string referenceChannel = "FL_az";  ///< the PSD's and spectrogram's channel (the test's)
};

/// @throws InputError for missing channels.
ReportSeries calcReportSeries(const ReportInputs& inputs, const ReportAnalysis& analysis,
                              const ReportSeriesSettings& settings = {});

/// The measured study band (centre, width, transition of the measured identification)
/// applied to the hub channels `hubs` of `history`, decimated as the identification does.
BandpassedHubs calcBandpassedHubs(const TimeHistory& history, const std::vector<std::string>& hubs,
                                  const PitchIdentification& band, double begin_s);

/// Writes report_data/: features.csv, psd_<reference>.csv, spectrogram_<reference>.csv (psd_FL_az.csv,
/// spectrogram_FL_az.csv for the default reference channel), bandpass_hubs.csv.
void writeReportData(const std::string& folder, const ReportAnalysis& analysis, const ReportSeries& series,
                     const ReportSeriesSettings& settings = {});

}  // namespace forkbench
