#pragma once
/// The output folder of a calibration run, shared by every objective: the inputs read as
/// text, and the folder prepared (resume fingerprint checked, stale result files removed).
#include "calibration/calibration_run.h"
#include "calibration/calibration_spec.h"

#include <string>

namespace forkbench {

/// The file's text. @throws InputError naming the file when it cannot be opened.
std::string readCalibrationInput(const std::string& path);

/// With --resume, checks that resume.json's fingerprint is this run's inputs' (--resume
/// continues only the same problem); removes the result files of an earlier run and writes
/// resume.json. @throws InputError for a fingerprint of other inputs.
void prepareCalibrationOutput(const CalibrationRunOptions& options, const CalibrationSpec& spec,
                              const std::string& specText);

}  // namespace forkbench
