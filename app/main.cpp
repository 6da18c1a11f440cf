#include "app/commands.h"
#include "app/remote_tasks.h"
#include "common/errors.h"
#include "common/mpi_session.h"
#include "common/remote_work.h"

#include <algorithm>
#include <iostream>
#include <optional>
#include "forkbench_revision.h"

namespace {

int runCommand(const forkbench::app::CommandAction& action) {
    using namespace forkbench;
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

/// The --jobs the command line gave the command (1 when it has none or none was given).
int jobsOption(const CLI::App& root) {
    for (const CLI::App* command : root.get_subcommands()) {
        const CLI::Option* jobs = command->get_option_no_throw("--jobs");
        if (jobs && jobs->count() > 0) return jobs->as<int>();
    }
    return 1;
}

/// Under mpirun: rank 0 runs the command and hands its simulations to the other ranks
/// (common/remote_work.h), which serve them on --jobs threads each until rank 0 is done.
int runUnderMpi(const CLI::App& root, const forkbench::app::CommandAction& action) {
    using namespace forkbench;
    std::optional<MpiSession> session;
    try {
        session.emplace();
    } catch (const ComputationError& e) {
        std::cerr << "forkbench: computation failed: " << e.what() << "\n";
        return 1;
    }
    if (session->rank() > 0) {
        serveRemoteWork(*session, std::max(1, jobsOption(root)), app::remoteTaskHandlers());
        return 0;
    }
    const RemoteWork work(*session);
    return runCommand(action);
}

}  // namespace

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
    return forkbench::launchedUnderMpi() ? runUnderMpi(root, action) : runCommand(action);
}
