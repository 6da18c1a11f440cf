#include "app/commands.h"
#include "common/errors.h"

#include <iostream>
#include "forkbench_revision.h"

int main(int argc, char** argv) {
    using namespace forkbench;
    CLI::App root{"forkbench: a virtual test bench for the structural loads of counterbalance forklift trucks"};
    root.require_subcommand(1);
    root.set_version_flag("--version", std::string(FORKBENCH_VERSION " (" FORKBENCH_GIT_REVISION ")"));
    app::CommandAction action;
    app::addSimulateCommand(root, action);
    app::addModesCommand(root, action);
    app::addExtensionsCommand(root, action);
    app::addLoadsCommand(root, action);
    app::addReportCommand(root, action);
    app::addRunCommand(root, action);
    app::addCalibrateCommand(root, action);
    app::addDiagnoseCommand(root, action);
    app::addMassPropsCommand(root, action);
    app::addCampaignCommand(root, action);
    try {
        root.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return root.exit(e);
    } catch (const CLI::ParseError& e) {
        root.exit(e);
        return 2;
    }
    try {
        return action ? action() : 2;
    } catch (const InputError& e) {
        std::cerr << "forkbench: error: " << e.what() << "\n";
        return 2;
    } catch (const ComputationError& e) {
        std::cerr << "forkbench: computation failed: " << e.what() << "\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "forkbench: internal error: " << e.what() << "\n";
        return 1;
    }
}
