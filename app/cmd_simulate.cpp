#include "app/cli_options.h"
#include "app/commands.h"
#include "common/output_folder.h"
#include "bench/extensions/model_extension.h"
#include "common/test_definition.h"
#include "reports/simulation_outputs.h"

#include <cmath>
#include <functional>
#include <iostream>
#include <memory>

namespace forkbench::app {

namespace {
struct SimulateArgs {
    std::string vehicle, test, out = "forkbench-out/simulate";
    std::vector<std::string> extensions;
    std::string excitation;
};

int runBrakingSimulation(const SimulateArgs& a, const VehicleSpec& vehicle, const TestDefinition& test,
                         const std::function<void(const std::string&)>& progress) {
    BrakingTestOptions options;
    options.progress = progress;
    const BrakingOutcome o = simulateBrakingTest(vehicle, test, options);
    writeBrakingOutputs(a.out, vehicle, test, o);
    const BrakingFeatures& f = o.features;
    std::cout << "simulate: " << vehicle.name << " on " << test.name << " (braking from "
              << f.speedAtBrake_mps * 3.6 << " km/h): ";
    if (std::isfinite(f.stopTime_s))
        std::cout << "stops at " << f.stopTime_s << " s after " << f.stoppingDistance_m << " m, mean deceleration "
                  << f.meanDeceleration_mps2 << " m/s^2";
    else
        std::cout << "no stop within the record (" << f.stoppingDistance_m << " m braked)";
    std::cout << ", peak " << f.peakDeceleration_mps2 << " m/s^2; " << o.run.simulatedTime_s << " s simulated in "
              << o.wallTime_s << " s -> " << a.out << "\n";
    return 0;
}

int runLiftCycleSimulation(const SimulateArgs& a, const VehicleSpec& vehicle, const TestDefinition& test,
                           const std::function<void(const std::string&)>& progress) {
    LiftCycleOptions options;
    options.progress = progress;
    const LiftCycleOutcome o = simulateLiftCycle(vehicle, test, options);
    writeLiftCycleOutputs(a.out, vehicle, test, o);
    const LiftCycleFeatures& f = o.features;
    std::cout << "simulate: " << vehicle.name << " on " << test.name << " (lift cycle): carriage lift " << f.startLift_m
              << " -> max " << f.maxLift_m << " -> " << f.endLift_m << " m, chain ratio " << f.chainRatio
              << ", lift pressure " << f.startPressure_Pa * 1e-6 << " MPa at rest (hand " << f.staticPressureHand_Pa * 1e-6
              << "), peak " << f.peakPressure_Pa * 1e-6 << " MPa, chains " << f.minChainTension_N << " to "
              << f.maxChainTension_N << " N, end stops up to " << f.peakStopForce_N << " N; " << o.run.simulatedTime_s
              << " s simulated in " << o.wallTime_s << " s -> " << a.out << "\n";
    return 0;
}

int runSimulate(const SimulateArgs& a) {
    VehicleSpec vehicle = readVehicleSpec(a.vehicle);
    if (!a.excitation.empty()) vehicle.excitation = parseExcitation(a.excitation);
    std::vector<ExtensionSetting> settings;
    for (const auto& text : a.extensions) settings.push_back(parseExtensionSetting(text));
    applyExtensions(vehicle, settings, "--extension");
    const TestDefinition test = readTestDefinition(a.test);
    const OutputFolderLock lock(a.out, "simulate");
    removeSimulationOutputs(a.out);
    const auto progress = [](const std::string& m) { std::cerr << "simulate: " << m << "\n"; };
    if (test.kind == TestKind::Braking) return runBrakingSimulation(a, vehicle, test, progress);
    if (test.kind == TestKind::LiftCycle) return runLiftCycleSimulation(a, vehicle, test, progress);
    SimulationOptions options;
    options.bump.progress = progress;
    const SimulationOutcome o = simulateBumpTest(vehicle, test, options);
    writeSimulationOutputs(a.out, vehicle, test, o);
    std::cout << "simulate: " << vehicle.name << " on " << test.name << ": pk1 " << o.pk1.value_mps2 << " m/s^2 at "
              << o.pk1.time_s << " s, pk2 " << o.pk2.value_mps2 << " m/s^2 at " << o.pk2.time_s << " s, pitch "
              << o.pitchModal_hz << " Hz; " << o.run.simulatedTime_s << " s simulated in " << o.wallTime_s
              << " s -> " << a.out << "\n";
    return 0;
}
}  // namespace

void addSimulateCommand(CLI::App& root, CommandAction& action) {
    auto args = std::make_shared<SimulateArgs>();
    CLI::App* cmd = root.add_subcommand(
        "simulate",
        "Run the test of a test.json on a vehicle. A bump test (kind \"bump\"): static equilibrium, linearised "
        "modes, run-up and the recorded crossing. A braking test (kind \"braking\"): static equilibrium, run-up "
        "and the braking record, with motion.csv (speed, distance, deceleration). A lift cycle (kind \"lift_cycle\"): the "
        "truck standing, the mast's lift following the test's valve command, its cylinders, chains, end stops and "
        "rollers in loads.csv. Writes channels.csv (the rig's "
        "layout and conditioning), loads.csv, summary.json and timing.json. The pitch_signal_hz feature is the measured-data estimator (band-pass "
        "phase classification, damped-sine fit) applied to the simulated hub signals.");
    addVehicleOption(*cmd, args->vehicle);
    addTestOption(*cmd, args->test, Presence::required, DatasetUse::testJsonOnly);
    addOutFolderOption(*cmd, args->out);
    cmd->add_option("--extension", args->extensions,
                    "switch on a model extension, ID[:key=value,...] (see `forkbench extensions`); repeatable");
    addExcitationOption(*cmd, args->excitation);
    cmd->callback([args, &action] { action = [args] { return runSimulate(*args); }; });
}

}  // namespace forkbench::app
