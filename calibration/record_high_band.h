#pragma once
/// The record objective's high band (record_objective.h explains the residual): per record
/// channel (and, with spec.highBandForeAft, its sensor's fore-aft channel) the energy
/// envelope of each octave above spec.highBandSplit_hz up to the rig's low-pass
/// (measurement/band_split_residual.h), sampled every spec.highBandStep_s on the window,
/// of the odd runs (fitted) and the even runs (held out).
#include "calibration/calibration_spec.h"
#include "measurement/band_split_residual.h"
#include "measurement/run_split.h"

#include <string>
#include <vector>

namespace forkbench {

/// Channel, band, sample.
using BandEnvelopes = std::vector<std::vector<std::vector<double>>>;

struct RecordHighBand {
    BandSplitSettings split;
    std::vector<std::string> channels;     ///< the record channels, then fore-aft ones
    std::vector<std::size_t> scaleChannel; ///< per channel: the record channel whose RMS scales it
    std::vector<std::size_t> samples;      ///< record sample indices compared
    BandEnvelopes fit, heldout;            ///< of the odd and of the even runs
    std::vector<double> fitRms, heldoutRms;  ///< per channel: sqrt(mean_k sum_b e^2) [m/s^2]
    bool empty() const { return samples.empty(); }
    std::size_t residualCount() const;
};

/// Empty when spec.highBandWeight is 0. `recordChannels` are the record objective's, the
/// window [window_begin_s, window_end_s] and the front impact t_f its own.
/// @throws InputError for a rig whose low-pass leaves less than an octave above the split,
/// or a channel without energy there.
RecordHighBand makeRecordHighBand(const RunSplit& split, const TestDefinition& test,
                                  const std::vector<std::string>& recordChannels, const RecordObjectiveSpec& spec,
                                  double frontImpact_s, double windowBegin_s, double windowEnd_s);

/// A record's envelopes at the high band's samples (a simulated record as one run).
/// @throws ComputationError if the record is shorter than the window.
BandEnvelopes highBandEnvelopes(const RecordHighBand& h, const TimeHistory& record);

/// The residuals w_h (e_s - e_m) / (rms_c sqrt(K_h C)) against the fitted envelopes, in
/// channel, band, sample order; `recordRms` per record channel, C their count.
void appendHighBandResiduals(std::vector<double>& residuals, const RecordHighBand& h, const TimeHistory& simulated,
                             const std::vector<double>& recordRms, double weight);

/// The noise of those residuals: the odd runs' scatter of each envelope sample over
/// sqrt(runs), inflated by sqrt(L / spacing) for the envelope's correlation length L, the
/// smoothing span plus 1 / the band's width (samples closer than L are not independent),
/// scaled like the residual.
void appendHighBandNoise(std::vector<double>& noise, const RecordHighBand& h, const RunSplit& split,
                         const std::vector<double>& recordRms, double weight);

/// Per channel the RMS envelope error of `simulated` over the measured envelope RMS, against
/// the fitted or the held-out half.
std::vector<double> highBandRelativeRms(const RecordHighBand& h, const TimeHistory& simulated, bool heldout);

}  // namespace forkbench
