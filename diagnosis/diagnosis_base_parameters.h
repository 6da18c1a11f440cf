#pragma once
/// The base parameters a diagnosis fits (the base model and every candidate), as data:
/// data/diagnosis/base-parameters.json (every diagnosis) followed, without --fast, by
/// data/diagnosis/base-parameters-full-only.json; both in the calibration spec's format
/// (calibration_spec.h), of which only "parameters" is read. Compiled in at configure time,
/// so the executable needs no data folder.
#include "calibration/calibration_spec.h"

namespace forkbench {

/// The parameters in file order; spec.file and each field read "diagnosis base parameters"
/// and the parameter's name in messages. @throws InputError if a built-in file is invalid.
CalibrationSpec diagnosisBaseParameters(bool fast);

}  // namespace forkbench
