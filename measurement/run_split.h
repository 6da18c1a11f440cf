#pragma once
/// The runs of a measured test split into the half a fit sees and the half held out.
///
/// The runs are aligned on both impacts first (run_alignment.h), then split by their number:
/// the average of the odd runs (1, 3, 5, ...) is what a fit sees; the average of the even runs
/// (2, 4, ...) and each even run on its own are held out. The calibration and the diagnosis
/// split the same way, so a calibrated model's held-out record is the diagnosis's too.
#include "measurement/features.h"
#include "measurement/measured_dataset.h"
#include "measurement/run_alignment.h"

#include <string>
#include <vector>

namespace forkbench {

struct RunSplit {
    std::vector<TimeHistory> runs;        ///< every run, aligned, in run order
    std::vector<RunOffsets> offsets;      ///< the alignment's offsets, per run
    std::vector<const TimeHistory*> odd;  ///< runs 1, 3, 5, ... (into `runs`)
    std::vector<const TimeHistory*> even; ///< runs 2, 4, ...
    TimeHistory fitAverage;               ///< average of the odd runs
    TimeHistory heldoutAverage;           ///< average of the even runs
};

/// @param purpose  what needs the split, for the message ("the diagnosis", "the record objective")
/// @throws InputError with fewer than two runs (nothing to hold out), naming the runs folder.
/// The result owns the runs: do not copy it if `odd` / `even` must stay valid (move it).
RunSplit splitRunsOddEven(const MeasuredDataset& dataset, const FeatureWindows& windows, const std::string& purpose);

}  // namespace forkbench
