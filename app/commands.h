#pragma once
/// Each forkbench subcommand registers itself on the root CLI11 app. When the user picks
/// it, its callback stores the action to run; main() runs it and maps the error types onto
/// the exit codes of docs/interface.md (0 ok, 2 bad usage or input, 1 computation failed).
#include <CLI/CLI.hpp>

#include <functional>

namespace forkbench::app {

using CommandAction = std::function<int()>;

void addSimulateCommand(CLI::App& root, CommandAction& action);
void addModesCommand(CLI::App& root, CommandAction& action);
void addExtensionsCommand(CLI::App& root, CommandAction& action);
void addLoadsCommand(CLI::App& root, CommandAction& action);
void addReportCommand(CLI::App& root, CommandAction& action);
void addRunCommand(CLI::App& root, CommandAction& action);
void addCalibrateCommand(CLI::App& root, CommandAction& action);
void addDiagnoseCommand(CLI::App& root, CommandAction& action);
void addMassPropsCommand(CLI::App& root, CommandAction& action);
void addCampaignCommand(CLI::App& root, CommandAction& action);

}  // namespace forkbench::app
