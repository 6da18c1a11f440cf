#pragma once
/// An extension's signature (model_extension.h: channels, windows, band, declared from its
/// physics before any fit) resolved on a dataset, and the residual inside it: what the
/// verdict requires to fall on held-out data, besides the overall residual, so that a
/// candidate is named for showing its own effect and not for absorbing a base-model error
/// somewhere else in the record.
///
/// The residual in a signature is the band-split residual (band_split_residual.h)
/// restricted to the signature's channels and window samples and to its band: below the
/// split, the low-band residual band-passed to [low_hz, min(high_hz, split)] (zero-phase
/// Butterworth, the split's order); above it, the envelopes of the high bands that overlap
/// [max(low_hz, split), high_hz]. RMS over the channels and samples, m/s^2.
#include "bench/extensions/model_extension.h"
#include "diagnosis/diagnosis_data.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace forkbench {

struct ResolvedSignature {
    ExtensionSignature declared;
    std::vector<std::string> channels;                        ///< those the dataset has
    std::vector<std::pair<std::size_t, std::size_t>> spans;   ///< sample ranges [a, b), merged, inside the window
    double windowSeconds = 0;                                 ///< their total length
    bool low = false;                                         ///< a part below the split
    double lowPass_hz = 0, highPass_hz = 0;                   ///< of the low band; 0: none
    std::vector<std::size_t> envelopes;                       ///< high bands (highBandEdges order)
    std::string bandText;                                     ///< "40-400 Hz" as compared
};

/// Resolves the windows on the measured free-fall plateaus of the dataset's average (hub
/// vertical channels of the anchor's axle) and the band on the data's band split.
/// @throws InputError if the dataset has none of the signature's channels, or the window or
/// the band is empty on it (naming the extension).
ResolvedSignature resolveSignature(const std::string& id, const ExtensionSignature& declared, const DiagnosisData& data);

/// The residual of `model` against `measured` inside the signature, m/s^2.
double signatureResidualRms(const DiagnosisData& data, const ResolvedSignature& signature, const BandSplit& model,
                            const BandSplit& measured);

/// The level of one record inside the signature's band, sample by sample over the compared
/// window [data.begin, data.end): sqrt of the mean over the signature's channels of the
/// band-passed low band squared plus the squared envelopes of its high bands, m/s^2 (what
/// the report plots for the measured, the base and the extended record).
std::vector<double> signatureLevel(const DiagnosisData& data, const ResolvedSignature& signature, const BandSplit& bands);

}  // namespace forkbench
