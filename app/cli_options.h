#pragma once
/// The options several forkbench commands share, each added here with its one name, help text
/// and check, so that `forkbench <command> --help` describes the same option the same way in
/// every command. Options only one command has stay in that command's file.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

namespace forkbench::app {

/// Whether an input option must be given or has a default (shown in the help).
enum class Presence { required, defaulted };

/// What a command reads of the measured dataset folder given by --test.
enum class DatasetUse { wholeDataset, testJsonOnly };

/// Lets an input option name the bundled data as the repository does (`data/...`) from any
/// working directory: a relative path that does not exist there is looked up in the
/// installation's data (common/bundled_data.h). Defaults go through the same lookup.
CLI::Option* lookUpBundledData(CLI::Option* option);

/// --vehicle FILE: the vehicle file (data/vehicles/<truck>/vehicle.json).
CLI::Option* addVehicleOption(CLI::App& command, std::string& file, Presence presence = Presence::required);

/// --test FOLDER: the measured dataset folder (test.json, average.csv, runs/).
CLI::Option* addTestOption(CLI::App& command, std::string& folder, Presence presence = Presence::required,
                           DatasetUse use = DatasetUse::wholeDataset);

/// --out FOLDER, with its default shown; `help` says what the folder holds when it is more
/// than the command's output.
CLI::Option* addOutFolderOption(CLI::App& command, std::string& folder, const std::string& help = "output folder");

/// --jobs N (positive, default shown): "<whatRunsInParallel>; results do not depend on it".
CLI::Option* addJobsOption(CLI::App& command, int& jobs, const std::string& whatRunsInParallel);

/// --max-evals N (positive); `help` names the budget and its default. Unset when not given.
CLI::Option* addMaxEvalsOption(CLI::App& command, std::optional<int>& maxEvaluations, const std::string& help);

/// --resume: continue a killed run in the same --out from the evaluations in `historyFiles`.
CLI::Option* addResumeFlag(CLI::App& command, bool& resume, const std::string& historyFiles);

/// --excitation contact|imposed: overrides the vehicle file's excitation; `note` (if any) adds
/// what the choice changes in this command.
CLI::Option* addExcitationOption(CLI::App& command, std::string& excitation, const std::string& note = "");

}  // namespace forkbench::app
