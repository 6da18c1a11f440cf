#pragma once
/// Synthetic four-hub vertical accelerations for the feature tests: damped modes with known
/// frequencies, decay rates and front/rear phases, excited at given onsets, plus noise.
#include "loads/time_history.h"

#include <cmath>
#include <random>
#include <string>
#include <vector>

namespace forkbench::synthetic {

struct SyntheticMode {
    double frequency_hz;
    double decayRate_1ps;
    double frontAmplitude_mps2;
    double rearAmplitude_mps2;   ///< negative: rear in antiphase with the front
    double phase_rad;
};

/// FL = FR = sum of front parts, RL = RR = sum of rear parts; each onset restarts every mode
/// with amplitudes scaled by `onsetScale`; Gaussian noise of `noise_mps2` on every hub.
inline TimeHistory makeSyntheticHubs(const std::vector<SyntheticMode>& modes, const std::vector<double>& onsets_s,
                                     const std::vector<double>& onsetScale, double noise_mps2,
                                     double sampleRate_hz = 2000, double length_s = 5.0, unsigned seed = 1) {
    const double pi = std::acos(-1.0);
    TimeHistory h;
    const auto n = static_cast<std::size_t>(std::lround(length_s * sampleRate_hz));
    for (std::size_t k = 0; k < n; ++k) h.time_s.push_back(static_cast<double>(k) / sampleRate_hz);
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_mps2);
    for (const char* name : {"FL_az", "FR_az", "RL_az", "RR_az"}) {
        const bool front = name[0] == 'F';
        Channel& c = h.add(name, "m/s^2");
        c.values.assign(n, 0.0);
        for (std::size_t k = 0; k < n; ++k) {
            double v = noise_mps2 > 0 ? noise(rng) : 0.0;
            for (std::size_t s = 0; s < onsets_s.size(); ++s) {
                const double t = h.time_s[k] - onsets_s[s];
                if (t < 0) continue;
                for (const auto& m : modes) {
                    const double a = (front ? m.frontAmplitude_mps2 : m.rearAmplitude_mps2) * onsetScale[s];
                    v += a * std::exp(-m.decayRate_1ps * t) * std::sin(2 * pi * m.frequency_hz * t + m.phase_rad);
                }
            }
            c.values[k] = v;
        }
    }
    return h;
}

}  // namespace forkbench::synthetic
