#include "measurement/run_split.h"

#include "common/errors.h"

#include <sstream>

namespace forkbench {

RunSplit splitRunsOddEven(const MeasuredDataset& dataset, const FeatureWindows& windows, const std::string& purpose) {
    if (dataset.runs.size() < 2) {
        std::ostringstream msg;
        msg << dataset.test.folder << "/runs: " << dataset.runs.size() << " run(s); " << purpose
            << " needs at least two, to hold the even runs out of every fit";
        throw InputError(msg.str());
    }
    RunSplit s;
    AlignedRuns aligned = alignRunsOnImpacts(dataset.runs, windows);
    s.runs = std::move(aligned.runs);
    s.offsets = std::move(aligned.offsets);
    for (std::size_t r = 0; r < s.runs.size(); ++r) (r % 2 == 0 ? s.odd : s.even).push_back(&s.runs[r]);
    s.fitAverage = averageRuns(s.odd);
    s.heldoutAverage = averageRuns(s.even);
    return s;
}

}  // namespace forkbench
