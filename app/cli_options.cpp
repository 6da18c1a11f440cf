#include "app/cli_options.h"

#include "bench/vehicle_spec.h"
#include "common/bundled_data.h"

namespace forkbench::app {

namespace {
/// A defaulted option shows its default as given (`data/...`) and is forced through its
/// transform so the default is looked up like a value the user typed.
CLI::Option* withPresence(CLI::Option* option, Presence presence) {
    return presence == Presence::required ? option->required() : option->capture_default_str()->force_callback();
}
}  // namespace

CLI::Option* lookUpBundledData(CLI::Option* option) {
    return option->transform([](const std::string& path) { return resolveBundledPath(path); });
}

CLI::Option* addVehicleOption(CLI::App& command, std::string& file, Presence presence) {
    CLI::Option* o = command.add_option("--vehicle", file, "vehicle file (data/vehicles/<truck>/vehicle.json)");
    return withPresence(lookUpBundledData(o), presence);
}

CLI::Option* addTestOption(CLI::App& command, std::string& folder, Presence presence, DatasetUse use) {
    CLI::Option* o = command.add_option("--test", folder,
                                        use == DatasetUse::testJsonOnly
                                            ? "measured dataset folder; only its test.json is used"
                                            : "measured dataset folder (test.json, average.csv, runs/)");
    return withPresence(lookUpBundledData(o), presence);
}

CLI::Option* addOutFolderOption(CLI::App& command, std::string& folder, const std::string& help) {
    return command.add_option("--out", folder, help)->capture_default_str();
}

CLI::Option* addJobsOption(CLI::App& command, int& jobs, const std::string& whatRunsInParallel) {
    return command.add_option("--jobs", jobs, whatRunsInParallel + "; results do not depend on it")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
}

CLI::Option* addMaxEvalsOption(CLI::App& command, std::optional<int>& maxEvaluations, const std::string& help) {
    return command.add_option("--max-evals", maxEvaluations, help)->check(CLI::PositiveNumber);
}

CLI::Option* addResumeFlag(CLI::App& command, bool& resume, const std::string& historyFiles) {
    return command.add_flag("--resume", resume,
                            "continue a killed run in the same --out: finished evaluations are read from " +
                                historyFiles + ", not repeated");
}

CLI::Option* addExcitationOption(CLI::App& command, std::string& excitation, const std::string& note) {
    return command
        .add_option("--excitation", excitation,
                    "override the vehicle file's excitation: contact (unilateral tyre contacts) or imposed (the "
                    "road profile imposed on the tyres through bilateral springs, no lift-off)" +
                        (note.empty() ? std::string() : "; " + note))
        ->check(CLI::IsMember({toString(Excitation::Contact), toString(Excitation::Imposed)}));
}

}  // namespace forkbench::app
