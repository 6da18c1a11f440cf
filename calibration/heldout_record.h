#pragma once
/// Never better on paper and worse in fact: the calibrated model's record against the runs
/// the fit did not see, beside the uncalibrated model's, for every objective. The record
/// conditioning is the record objective's (record_objective.h); "worse" is the held-out
/// relative mean square (mean over the channels of (RMS residual / measured RMS)^2) of the
/// calibrated model above the initial model's. The command's summary line, calibration.json
/// and the report's verdict box all quote this one judgement.
#include "calibration/record_objective.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

struct HeldoutRecordCheck {
    RecordComparison fitInitial, fitCalibrated;          ///< against the odd runs
    RecordComparison heldoutInitial, heldoutCalibrated;  ///< against the even runs
    bool worse = false;
    std::string verdict;  ///< one line: better or worse on held-out data, by how much
};

HeldoutRecordCheck checkHeldoutRecord(const RecordTargets& targets, const RecordObjectiveSpec& spec,
                                      const TimeHistory& initial, const RecordFeatures& initialFeatures,
                                      const TimeHistory& calibrated, const RecordFeatures& calibratedFeatures);

/// calibration.json's "record": per channel and half, RMS and correlation before and after;
/// the features of each half; the held-out judgement.
nlohmann::json heldoutRecordJson(const HeldoutRecordCheck& check, const RecordTargets& targets,
                                 const RecordObjectiveSpec& spec);

}  // namespace forkbench
