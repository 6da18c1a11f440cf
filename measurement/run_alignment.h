#pragma once
/// Aligns the runs of a bump test on both axle impacts before they are averaged.
///
/// The rig aligns every run on its front-wheel impact, but the runs differ in speed by a
/// per cent or so, so the rear impact, a wheelbase later, falls milliseconds apart from
/// run to run (8 ms at 1 % on a 0.8 s delay). Averaged as recorded, each rear impact is
/// smeared over those milliseconds, and a model that hits softer (a rounded obstacle, a
/// softer tyre) matches the smear: a spurious cause. Here each run is shifted in time,
/// by one offset over the front part of the record and another after the rear impact
/// (blended linearly in between), each found by cross-correlating the run with the average
/// of all runs on that impact's window, refined by a parabola through the peak to a
/// fraction of a sample, and the average is made again from the shifted runs (three passes).
/// The offsets are centred (mean zero), so the aligned average keeps the runs' mean timing,
/// which belongs to the test's nominal speed. Uses the data only, never a model.
#include "measurement/features.h"
#include "loads/time_history.h"

#include <vector>

namespace forkbench {

struct RunOffsets {
    double front_s = 0;  ///< the run is read this much later over the front part of the record
    double rear_s = 0;   ///< and this much later from the rear impact on
};

struct AlignedRuns {
    std::vector<TimeHistory> runs;     ///< each run shifted onto the common timing
    std::vector<RunOffsets> offsets;   ///< per run, centred over the runs
};

struct RunAlignmentOptions {
    double maxLag_s = 0.04;      ///< the largest offset searched (5 % speed on a 0.8 s delay)
    double windowBefore_s = 0.05;
    double windowAfter_s = 0.35; ///< the impact window [t - before, t + after]
    int passes = 3;
};

/// @param windows  the impact times of the record (features.h)
AlignedRuns alignRunsOnImpacts(const std::vector<TimeHistory>& runs, const FeatureWindows& windows,
                               const RunAlignmentOptions& options = {});

/// The run read `offset(t)` later: offset = front before the blend, rear after it, linear
/// in [blendStart_s, blendEnd_s]; cubic (Catmull-Rom) interpolation, ends held.
TimeHistory shiftRun(const TimeHistory& run, const RunOffsets& offsets, double blendStart_s, double blendEnd_s);

/// Sample-wise average of runs that share one time base.
TimeHistory averageRuns(const std::vector<const TimeHistory*>& runs);

}  // namespace forkbench
