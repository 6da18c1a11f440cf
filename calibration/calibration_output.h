#pragma once
/// The output folder of a calibration run, shared by every objective: the inputs read as
/// text, and the folder prepared (resume fingerprint checked, stale result files removed).
#include "calibration/calibration_run.h"
#include "calibration/calibration_spec.h"
#include "common/output_folder.h"

#include <string>

namespace forkbench {

/// The file's text. @throws InputError naming the file when it cannot be opened.
std::string readCalibrationInput(const std::string& path);

/// With --resume, checks that resume.json's fingerprint is this run's inputs' (--resume
/// continues only the same problem); removes the result files of an earlier run and writes
/// resume.json. Returns the output folder's lock, to be held until the run ends.
/// @throws InputError for a fingerprint of other inputs or a folder another command holds.
[[nodiscard]] OutputFolderLock prepareCalibrationOutput(const CalibrationRunOptions& options, const CalibrationSpec& spec,
                              const std::string& specText);

}  // namespace forkbench
