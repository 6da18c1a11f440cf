#pragma once
/// The record objective: targets that describe the truck, not three samples of it.
///
/// Fitted on the average of the odd runs, judged on the average of the even runs
/// (measurement/run_split.h). Both halves and every simulated record pass through the same
/// conditioning: the channels low-passed (zero-phase Butterworth, spec.lowpass_hz, single-pass
/// order spec.lowpassOrder) and sampled every spec.residualStep_s on the window
/// [t_f + b, t_r + e]. The residual vector, whose sum of squares least squares minimises, is
///   record:   w_r (s_ck - m_ck) / (rms_c sqrt(K_c C))    for the C channels, K_c samples each:
///             its sum of squares is w_r^2 times the mean over the channels of the squared
///             relative RMS error (1: a record wholly wrong);
///   high band: w_h (e_s - e_m) / (rms_c sqrt(K_h C))  for the same channels and (with
///             spec.highBandForeAft) their sensors' fore-aft channels, each octave b
///             of the high band (measurement/band_split_residual.h: above
///             spec.highBandSplit_hz to the rig's low-pass) sampled every spec.highBandStep_s
///             on the window: e the band's energy envelope (of the odd runs' mean power, less
///             the approach's noise floor; a simulated record as one run). Scaled by the
///             channel's record RMS like its record block, so an error of 1 m/s^2 costs the
///             same in either band: the two blocks together are the mean over the channels of
///             the squared RMS of the two-part residual (the diagnosis's band split) over the
///             record's RMS. Envelopes, not samples: the ringing of the impacts falls a little
///             apart from run to run, so the runs' average cancels it, while its energy
///             repeats. It fixes what the 12 Hz record cannot see, the damping of the hub
///             bushings and the contacts, which sets how the impacts ring, without trading
///             the record for it (the ringing is a small part of a channel's signal). A
///             fore-aft channel is scaled by its sensor's record channel: it is the one that
///             sees the hub bushings' fore-aft terms, which the vertical channels barely do;
///   features: w_f rho(e), e = (y_s - y_m) / (y_m tol_y), for pk1, pk2 (the contract's peaks
///             of the unfiltered FL_az) and the pitch and bounce lines (the band-pass
///             mode-phase identification of measurement/pitch_identification.h, run on the
///             simulated hubs exactly as on the measured ones), with the Cauchy loss
///             rho(e) = sign(e) sqrt(ln(1 + e^2)): quadratic within the tolerance (a feature at
///             its tolerance weighs w_f^2 ln 2), logarithmic far outside it. The weight w_f is
///             by default 1 / sqrt(N), N = 2 f_c T C the independent samples of the low-passed
///             record (T the window, C the channels): a feature is one number out of the
///             record, so it weighs as much as one independent sample of it, and four features
///             can neither outweigh the record they summarise nor vanish in it. A feature the
///             model cannot reach (a line pattern its structure does not have) must not buy
///             itself at the price of the whole record, which is what the loads follow: it is
///             reported failed instead.
/// A line the simulated record does not show counts lineFailureResidual tolerances off. The
/// lines are compared by their mode shape (pitch: front and rear in antiphase, bounce: in
/// phase), so a model whose antiphase line lies below its in-phase one while the truck's lies
/// above fails the pattern and carries the whole frequency error on both lines.
///
/// The noise of each residual, for the confidence intervals (confidence_intervals.h), comes
/// from the run-to-run scatter of the odd runs: per sample the across-run standard deviation
/// of the filtered runs over sqrt(N), scaled like the residual and inflated by
/// sqrt(fs_residual / (2 f_c)) because samples closer than the filter's correlation length
/// are not independent; per feature the standard deviation of the feature over the odd runs,
/// over sqrt(N).
#include "calibration/calibration_spec.h"
#include "calibration/record_high_band.h"
#include "measurement/features.h"
#include "measurement/measured_dataset.h"
#include "measurement/run_split.h"
#include "measurement/simulation.h"

#include <string>
#include <vector>

namespace forkbench {

/// pk1, pk2 and the two body lines of one record.
struct RecordFeatures {
    double pk1_mps2 = 0, pk2_mps2 = 0;
    bool linesFound = false;
    std::string linesError;          ///< why not, when !linesFound
    double pitch_hz = 0, bounce_hz = 0;
    bool patternConsistent = false;  ///< the identification's own check (pitch_identification.h)
    bool pitchAboveBounce() const { return pitch_hz > bounce_hz; }
};

/// The features of a measured average (or any record with the measured layout).
RecordFeatures calcRecordFeatures(const TimeHistory& record, const TestDefinition& test, double wheelbase_m);
/// The features of a simulation run with SimulationOptions::identifyPitchSignal.
RecordFeatures recordFeaturesOf(const SimulationOutcome& outcome);

/// The measured side of the objective.
struct RecordTargets {
    FeatureWindows windows;
    std::vector<std::string> channels;
    double window_begin_s = 0, window_end_s = 0;
    std::vector<std::size_t> samples;            ///< record sample indices compared
    std::vector<std::vector<double>> fit;        ///< per channel: filtered odd-run average at `samples`
    std::vector<std::vector<double>> heldout;    ///< per channel: filtered even-run average
    std::vector<double> fitRms, heldoutRms;      ///< per channel RMS of the above [m/s^2]
    RecordHighBand highBand;                     ///< empty when spec.highBandWeight is 0
    RecordFeatures fitFeatures, heldoutFeatures;
    std::vector<double> noise;                   ///< per residual, in residual units
    double independentSamples = 0;               ///< N = 2 f_c T C
    double featureWeight = 0;                    ///< w_f: the spec's, or 1 / sqrt(N) when it gives 0
    int fitRuns = 0, heldoutRuns = 0;
    std::vector<std::string> notes;              ///< e.g. odd runs whose lines were not found
};

/// @throws InputError for a channel not in the dataset, a window outside the record, fewer
/// than two runs, or a record whose body lines cannot be identified on the fit half.
RecordTargets makeRecordTargets(const MeasuredDataset& dataset, const RunSplit& split, double wheelbase_m,
                                const RecordObjectiveSpec& spec);

/// The feature block's loss: sign(e) sqrt(ln(1 + e^2)) of an error e in tolerances.
double robustFeatureResidual(double errorInTolerances);

/// The number of residuals: the samples of every channel, the high band's samples of every
/// channel and band, and the four features (in this order).
std::size_t recordResidualCount(const RecordTargets& targets);

/// The residual vector described above against the fit half.
/// @throws ComputationError if the simulated record is shorter than the window.
std::vector<double> recordResiduals(const RecordTargets& targets, const RecordObjectiveSpec& spec,
                                    const TimeHistory& simulated, const RecordFeatures& features);

/// The uncertainty of each residual for the confidence intervals, given the residuals at the
/// solution: per record sample the larger of its noise (the runs' scatter) and the channel's
/// RMS misfit times sqrt(L), L the misfit's integral correlation length in samples
/// (1 + 2 sum of its autocorrelation up to the first zero crossing): a misfit that the scatter
/// does not explain is model error, correlated over L samples, so it counts once per L
/// samples; per feature the larger of its noise and its own misfit.
std::vector<double> recordUncertainty(const RecordTargets& targets, const std::vector<double>& residuals);

/// How a model's record compares with one half of the runs (the report's and
/// calibration.json's before/after).
struct RecordComparison {
    std::vector<double> rms_mps2;     ///< per channel: RMS of (model - measured), filtered, on the window
    std::vector<double> correlation;  ///< per channel: Pearson correlation on the window
    double relativeMeanSquare = 0;    ///< mean over channels of (rms / measured rms)^2
    /// per high-band channel: RMS of its envelope error over the measured envelope RMS
    /// (empty without the block)
    std::vector<double> highBandRelativeRms;
    double highBandRelativeMeanSquare = 0;  ///< mean over the channels of its square
    RecordFeatures features;          ///< the model's
    double pk1Error_pct = 0, pk2Error_pct = 0, pitchError_pct = 0, bounceError_pct = 0;
    bool patternMatches = false;      ///< same order of the antiphase and in-phase lines as measured
};

/// @param heldout  compare with the even runs (else the odd runs)
RecordComparison compareRecord(const RecordTargets& targets, const RecordObjectiveSpec& spec,
                               const TimeHistory& simulated, const RecordFeatures& features, bool heldout);

/// The simulated channels conditioned as the targets (low-passed, at `samples`), per channel.
std::vector<std::vector<double>> conditionRecord(const RecordTargets& targets, const RecordObjectiveSpec& spec,
                                                 const TimeHistory& record);

}  // namespace forkbench
