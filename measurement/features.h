#pragma once
/// The features model updating compares (docs/interface.md, "Feature definitions"), computed
/// the same way from the measured average.csv and a simulated channels.csv.
///
/// With t_f = front_impact_time_s, L the wheelbase and v = speed_kmh / 3.6, the rear impact is
/// at t_r = t_f + L / v. Every window derives from t_f, t_r and the record:
///   pk1 = max FL_az on [t_f, t_r),
///   pk2 = max FL_az on [t_r + 0.2 s, t_r + 0.8 s] (the 0.2 s skips the front's own ringing
///         from the first rebound),
///   pitch: identifyPitchAndBounce on [t_f, end of record] with onsets {t_f, t_r},
///   free fall: the -1 g plateaus of FL_az over the whole record.
#include "measurement/free_fall.h"
#include "measurement/pitch_identification.h"
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <string>
#include <vector>

namespace forkbench {

/// The contract's offsets and the channel the peaks are read from.
struct FeatureDefinition {
    double pk2WindowBeginAfterRear_s = 0.2;  ///< pk2 window opens at t_r + this
    double pk2WindowEndAfterRear_s = 0.8;    ///< and closes (inclusive) at t_r + this
    std::string peakChannel = "FL_az";
    PitchIdentificationOptions pitch;
    FreeFallOptions freeFall;
};

struct FeatureWindows {
    double frontImpact_s = 0;  ///< t_f
    double rearImpact_s = 0;   ///< t_r = t_f + L / v
    double pk1Begin_s = 0, pk1End_s = 0;  ///< [t_f, t_r)
    double pk2Begin_s = 0, pk2End_s = 0;  ///< [t_r + 0.2, t_r + 0.8]
    double recordEnd_s = 0;    ///< last sample time + one step
};

/// @param recordEnd_s  end of the record the windows must fit in
/// @throws InputError if the wheelbase is not positive or a window leaves the record
/// (quoting t_r, L, v and the record end).
FeatureWindows calcFeatureWindows(const TestDefinition& test, double wheelbase_m, double recordEnd_s,
                                  const FeatureDefinition& definition = {});

struct SignalPeak {
    double value_mps2 = 0;
    double time_s = 0;
};

/// The largest sample of `values` with begin_s <= t < end_s, or t <= end_s when includeEnd
/// (times compared with a tolerance of 1e-6 sample steps, for times printed in a CSV).
/// The first sample wins a tie. @throws InputError if the window holds no sample.
SignalPeak findMaximum(const std::vector<double>& time_s, const std::vector<double>& values,
                       double begin_s, double end_s, bool includeEnd);

/// The features of the peak channel alone: what stands when the body lines cannot be
/// identified.
struct PeakFeatures {
    FeatureWindows windows;
    SignalPeak pk1, pk2;
    std::vector<FreeFallPlateau> freeFall;  ///< of the peak channel
};

struct SignalFeatures : PeakFeatures {
    PitchIdentification pitch;
};

/// The windows, pk1, pk2 and free-fall plateaus of `history` on definition.peakChannel.
/// @throws InputError for a missing channel or windows outside the record.
PeakFeatures extractPeakFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m,
                                 const FeatureDefinition& definition);

/// All features of `history` (measured or simulated, the measured column layout).
/// @throws InputError for missing channels or windows outside the record; ComputationError
/// if the pitch identification finds fewer than two lines.
SignalFeatures extractFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m,
                               const FeatureDefinition& definition);
/// The same with featureDefinitionFor(test).
SignalFeatures extractFeatures(const TimeHistory& history, const TestDefinition& test, double wheelbase_m);

/// The contract's definition on the test's channels: the peaks on its reference channel,
/// the body lines on its front and rear hub sensors' vertical channels.
FeatureDefinition featureDefinitionFor(const TestDefinition& test);

}  // namespace forkbench
