#pragma once
/// Spectra of a channel for the test report: the PSD and spectrogram the study shows.
///
/// Resolution is 1 / segment length: the bundled truck's two low lines are about 0.6 Hz
/// apart, so a PSD that separates them needs segments of 2 s or more; the span after the
/// front impact is about 4 s, so one segment over [t_f, end] (a Hann-windowed periodogram)
/// is the useful choice there, and the spectrogram trades resolution for time.
#include "loads/spectrum.h"
#include "loads/time_history.h"

#include <string>

namespace forkbench {

/// Welch PSD (Hann, 50 % overlap, segment means removed) of `channel` over [begin_s, end_s);
/// the segment is clipped to the window. Density in unit^2/Hz.
/// @throws InputError for a missing channel, an empty window or a segment under 2 samples.
Psd calcChannelPsd(const TimeHistory& history, const std::string& channel, double begin_s, double end_s,
                   double segment_s);

/// Spectrogram of the whole channel (Hann, the given overlap), frame times on the history's
/// time base. @throws InputError as calcChannelPsd.
Spectrogram calcChannelSpectrogram(const TimeHistory& history, const std::string& channel, double segment_s,
                                   double overlapFraction);

}  // namespace forkbench
