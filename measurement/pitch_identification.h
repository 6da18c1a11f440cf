#pragma once
/// Which of the two low resonances is the pitch mode, and their frequencies, from the four
/// hub vertical accelerations (the study's mode identification, made automatic). A pure
/// function of the signals: the same code runs on measured averages and simulated channels.
///
/// 1. Decimate the hub signals (zero-phase Butterworth anti-alias low-pass, order 4, at a
///    quarter of the reduced rate, which is at least 8 x maxFrequency_hz).
/// 2. On [analysisStart_s, end of record], the root-sum-square over the four hubs of the
///    Hann-windowed, zero-padded amplitude spectra; its largest peak in
///    [minFrequency_hz, maxFrequency_hz] and the largest one at least one Hann main-lobe
///    half-width (2 / T) away from it are the two lines f1 < f2 (not a fixed band). The second
///    must reach minLineRatio of the first: Hann side lobes (at most 2.4 %) are not lines.
/// 3. Zero-phase FIR band-pass (Hamming windowed sinc) around both lines: separation
///    d = f2 - f1, margin m = min(d, f1 / 2) beyond each line, transition width m:
///    centre (f1 + f2) / 2, bandwidth d + 2 m.
/// 4. Frequency estimate: a joint damped-sine fit (calibration/damped_sine_fit.h) of both lines
///    to the four band-passed hubs on [analysisStart_s, end], amplitudes restarting at each
///    onset (front and rear impact), the model passed through the same band-pass. It resolves
///    well below 0.01 Hz on clean decays; spectral peaks only seed it.
/// 5. Phase evidence per line from the fitted complex amplitudes c (per hub and onset), with
///    F = (c_FL + c_FR) / 2 and R = (c_RL + c_RR) / 2:
///    front-rear phase = arg sum_s F_s conj(R_s) (near 0 deg: bounce, near 180 deg: pitch),
///    the same for FL vs FR and RL vs RR (both near 0 for an in-plane mode), modal consistency
///    |sum_s F_s conj(R_s)| / sqrt(sum |F_s|^2 sum |R_s|^2) (1: one mode shape for every
///    impact), and the zero-lag correlation coefficient of the front and rear hub means of the
///    band-passed data with the other line's fitted part removed (-1 antiphase, +1 in phase).
///    The line with the larger |front-rear phase| is pitch, the other bounce. Front vs rear
///    counts as "in phase" below 90 deg and "antiphase" above (the sign of the modal cross
///    product's real part): measured modes are not exactly real (the bundled truck shows its
///    bounce line at about 56 deg), so a tighter band would reject genuine data.
#include "loads/time_history.h"

#include <string>
#include <vector>

namespace forkbench {

struct PitchIdentificationOptions {
    double minFrequency_hz = 1.0;   ///< search band for the two lines
    double maxFrequency_hz = 12.0;
    /// The weaker line's spectral amplitude relative to the stronger one, at least.
    double minLineRatio = 0.05;
    /// The two hubs of an axle (where it has two sensors) must be within this of 0 deg for a
    /// consistent pattern.
    double pairPhaseTolerance_deg = 45.0;
    /// The vertical channels of each axle's hub sensors (TestDefinition::front_sensors and
    /// rear_sensors), one or two each, left before right. An axle's signal is their mean.
    std::vector<std::string> front{"FL_az", "FR_az"}, rear{"RL_az", "RR_az"};
};

/// One resonance line with the evidence that classifies it.
struct ModeLineEvidence {
    double frequency_hz = 0;          ///< fitted damped frequency
    double spectralPeak_hz = 0;       ///< the interpolated spectrum peak that seeded the fit
    double decayRate_1ps = 0;         ///< sigma of exp(-sigma t)
    double dampingRatio = 0;          ///< sigma / sqrt(sigma^2 + (2 pi f)^2)
    double frontRearPhase_deg = 0;    ///< in (-180, 180]
    double frontPairPhase_deg = 0;    ///< front left vs front right (0 with one front sensor)
    double rearPairPhase_deg = 0;     ///< rear left vs rear right (0 with one rear sensor)
    double modalConsistency = 0;      ///< in [0, 1]
    double frontRearCorrelation = 0;  ///< in [-1, 1]
    double frontAmplitude_mps2 = 0;   ///< sqrt(sum_s |F_s|^2)
    double rearAmplitude_mps2 = 0;    ///< sqrt(sum_s |R_s|^2)
};

struct PitchIdentification {
    double pitch_hz = 0;   ///< = pitch.frequency_hz
    double bounce_hz = 0;  ///< = bounce.frequency_hz
    ModeLineEvidence pitch, bounce;
    /// Fronts in phase and rears in phase on both lines (within pairPhaseTolerance_deg),
    /// pitch antiphase (|front-rear phase| > 90 deg) and bounce in phase (< 90 deg).
    bool patternConsistent = false;
    double bandCentre_hz = 0, bandWidth_hz = 0, bandTransition_hz = 0;  ///< the FIR band-pass
    double analysisRate_hz = 0;        ///< after decimation
    double analysisStart_s = 0, analysisEnd_s = 0;
    std::vector<double> onsetTimes_s;
    double fitExplainedFraction = 0;   ///< R^2 of the band-passed hubs
    bool fitConverged = false;
};

/// @param hubs  the four hub channels named in `options`, uniform time base, m/s^2
/// @param analysisStart_s  t_f: the spectrum and fit use [analysisStart_s, end of record]
/// @param onsetTimes_s  excitation onsets (t_f, and t_r when the rear impact lies in the record)
/// @throws InputError for missing channels or times outside the record; ComputationError
/// when the spectrum shows fewer than two lines in the search band.
PitchIdentification identifyPitchAndBounce(const TimeHistory& hubs, double analysisStart_s,
                                           const std::vector<double>& onsetTimes_s,
                                           const PitchIdentificationOptions& options = {});

}  // namespace forkbench
