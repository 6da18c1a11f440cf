#pragma once
/// The residual the diagnosis fits and holds out: a record split at 40 Hz into a low band,
/// compared sample by sample, and the short-time energy of each octave of the high band,
/// compared as envelopes (phase-insensitive).
///
/// Why two measures: the low band (the bounce, pitch and impact pulses) repeats from run to
/// run and survives averaging, so a model is compared with the runs' average there. Above a
/// few tens of hertz the response is knocks and rattle (play, a loose battery, a stop): the
/// knocks fall a few milliseconds apart from run to run, so the average cancels them, and a
/// model that knocks, but not at the very instant of the average's mean, scores worse in the
/// time domain than a model that does not knock at all. Least squares then can never name
/// play. In the high band the model is therefore compared by energy: the mean over the runs
/// of each run's high-band power, smoothed over 20 ms, less the sensor noise floor (the
/// mean power before the front impact, where the truck rolls steadily), as an RMS envelope
/// in m/s^2. A model's record is treated the same way as one run.
///
/// Why octaves: one envelope over the whole high band weighs its total energy, which the
/// strongest (lowest) octave dominates; how that energy is spread over frequency, which
/// tells how sharp an impact is (a sharp obstacle edge or a stiff stop excites above
/// 160 Hz what a rounded edge or a soft one does not), would be lost. So the high band is
/// cut at split_hz, 2 split_hz, 4 split_hz, ... (every band at least an octave wide, the
/// top one reaching top_hz, the rig's low-pass), and each band has its own envelope. A
/// knock a few milliseconds off still costs only its slip in every band. Residual per
/// channel: mean over the window of (low_model - low_measured)^2 + sum over the bands of
/// (env_model - env_measured)^2.
#include "loads/time_history.h"

#include <string>
#include <vector>

namespace forkbench {

struct BandSplitSettings {
    double split_hz = 40.0;     ///< low band below (zero-phase Butterworth), high band above
    double top_hz = 0;          ///< upper end of the high band (the rig's low-pass); 0: one high band
    int order = 4;
    double smoothing_s = 0.02;  ///< centred moving average of the high-band power
    double quietBegin_s = 0, quietEnd_s = 0;  ///< the noise-floor segment (before the impact)
    std::size_t samples = 0;    ///< records are cut to this length before filtering (0: as is)
};

/// The split of a rig record: the high band up to the rig's low-pass (test.lowpass_hz; above
/// it the rig's filter leaves no signal to compare), the noise floor read on the quiet
/// approach from 50 ms after the record's start (past the filters' start-up) to 100 ms before
/// the front impact t_f (before the obstacle's first touch, with room for the runs'
/// alignment). The diagnosis and the record objective compare the high band alike.
BandSplitSettings rigBandSplit(double rigLowpass_hz, double frontImpact_s, std::size_t samples = 0);

/// The high band's lower edges: split_hz, 2 split_hz, 4 split_hz, ... while an edge is at
/// most top_hz / 2, so the top band spans one to two octaves up to top_hz. {split_hz} alone
/// when top_hz < 4 split_hz (or 0).
std::vector<double> highBandEdges(const BandSplitSettings& settings);

struct BandSplit {
    TimeHistory low;                     ///< low band of the (average) record
    std::vector<TimeHistory> envelopes;  ///< per high band (highBandEdges order):
                                         ///< sqrt(max(0, mean band power - floor)), m/s^2
};

/// Of several runs of one time base (the low band of their average, the envelopes of their
/// mean power per band), or of one record.
/// @throws InputError without records, or if they are shorter than settings.samples or the
/// filter's padding.
BandSplit splitBands(const std::vector<const TimeHistory*>& runs, const BandSplitSettings& settings);

/// Per channel (in `channels` order) the RMS over samples [begin, end) of the two-part
/// residual above, m/s^2. @throws ComputationError if a record is shorter than `end` or the
/// two splits have different high bands.
std::vector<double> bandSplitChannelRms(const BandSplit& model, const BandSplit& measured,
                                        const std::vector<std::string>& channels, std::size_t begin, std::size_t end);

}  // namespace forkbench
