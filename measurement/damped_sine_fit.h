#pragma once
/// Joint least-squares fit of a few damped sinusoids to several channels at once: shared
/// frequencies and decay rates (the modes), free amplitudes and phases per channel (the
/// mode shapes), restarted at every excitation onset and superposed.
///
/// Model of channel h at time t, lines i, onsets tau_s (the response to each impact adds to
/// the free decay of the earlier ones):
///   x_h(t) = sum_s sum_i [t >= tau_s] Re( c_{h,s,i} exp((-sigma_i + i 2 pi f_i)(t - tau_s)) ).
/// When the data were filtered by a linear filter, pass the same filter: each basis function
/// is filtered exactly as the data were, so the fit stays unbiased by the filter's transients
/// and edge handling (fitting a damped sine to a filtered record that starts abruptly is not).
/// Only rows in [fitBegin, fitEnd) enter the residual.
///
/// Variable projection: for given (f_i, sigma_i) the amplitudes are the linear least-squares
/// solution (Householder QR with column pivoting); Levenberg-Marquardt with a forward-
/// difference Jacobian adjusts (f_i, sigma_i) on the projected residual, within
/// frequency bounds and 0 <= sigma_i <= pi f_i (damping ratio below about 0.45).
#include <complex>
#include <cstddef>
#include <functional>
#include <vector>

namespace forkbench {

struct DampedSineLine {
    double frequency_hz = 0;   ///< damped natural frequency f
    double decayRate_1ps = 0;  ///< sigma: the envelope is exp(-sigma t)
};

struct DampedSineProblem {
    /// channels[h][k]: already filtered as `filter` does, sampled at sampleRate_hz from startTime_s.
    std::vector<std::vector<double>> channels;
    double sampleRate_hz = 0;
    double startTime_s = 0;
    std::vector<double> onsetTimes_s;   ///< at least one; each within the record
    std::size_t fitBegin = 0;           ///< first sample of the residual
    std::size_t fitEnd = 0;             ///< one past the last
    double minFrequency_hz = 0;         ///< bounds on every line's frequency
    double maxFrequency_hz = 0;
    /// Applied to every basis function (whole record) before fitting; identity if empty.
    std::function<std::vector<double>(const std::vector<double>&)> filter;
};

struct DampedSineFit {
    std::vector<DampedSineLine> lines;
    /// amplitude[h][s][i] = c_{h,s,i}: |c| the amplitude at onset s, arg c the phase.
    std::vector<std::vector<std::vector<std::complex<double>>>> amplitude;
    /// filteredComponent[h][i]: line i's (filtered) model of channel h over the whole record.
    std::vector<std::vector<std::vector<double>>> filteredComponent;
    double residualRms = 0;       ///< over the fitted rows and channels
    double explainedFraction = 0; ///< 1 - sum r^2 / sum y^2 (R^2 about zero)
    int iterations = 0;
    bool converged = false;       ///< relative cost change and step fell below tolerance
};

/// @throws InputError for inconsistent input (channel lengths, empty fit range, onsets
/// outside the record, initial lines outside the frequency bounds).
DampedSineFit fitDampedSines(const DampedSineProblem& problem, const std::vector<DampedSineLine>& initial);

}  // namespace forkbench
