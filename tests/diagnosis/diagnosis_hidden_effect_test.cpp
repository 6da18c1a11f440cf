// The hidden-effect tests of the diagnosis: a synthetic measured dataset made by the model
// with one extension switched on (seeded, inside physical ranges, with perturbed unfitted
// properties, other integrator settings, run scatter, noise, the rig's filter and
// averaging), diagnosed by `forkbench diagnose --fast` given only the folder. The named cause
// must be the hidden extension and its held-out gain positive; without a hidden effect the
// cause must be "none". Minutes each: label "long".
#include "bench/vehicle_spec.h"
#include "tests/support/synthetic_dataset.h"
#include "common/json_input.h"
#include "common/test_definition.h"
#include "tests/support/process.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

using namespace forkbench;

namespace {

const std::string kData = FORKBENCH_DATA_DIR;
const std::string kVehicle = kData + "/vehicles/traigo80/vehicle.json";

struct Diagnosed {
    std::string cause;
    double gain_pct = 0;
    nlohmann::json diagnosis;
    std::string err;
};

Diagnosed diagnoseHidden(const std::string& name, const std::string& hidden, std::uint64_t seed,
                         const std::vector<std::string>& extraArgs = {}) {
    const std::string dir = testing::TempDir() + "/forkbench_diagnosis_" + name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir + "/data");
    SyntheticDatasetOptions o;
    o.seed = seed;
    o.hiddenExtension = hidden;
    o.record_length_s = 2.6;
    const SyntheticDataset d = makeSyntheticDataset(readVehicleSpec(kVehicle),
                                                    readTestDefinition(kData + "/tests/traigo80-bump-11kmh"),
                                                    dir + "/data", o);
    if (!hidden.empty()) {
        std::cout << name << ": hidden effect changes the record by " << d.visibility_rms_mps2 << " m/s^2 RMS; truth";
        for (const auto& [key, value] : d.truth.values) std::cout << " " << key << " = " << value;
        std::cout << "\n";
    }
    std::vector<std::string> args = {"diagnose", "--vehicle", kVehicle, "--test", d.folder,
                                     "--out", dir + "/out", "--fast", "--jobs", "2"};
    for (const auto& a : extraArgs) args.push_back(a);
    const auto r = testing_process::runForkbench(args, dir + "/run");
    Diagnosed out;
    out.err = r.err;
    EXPECT_EQ(r.code, 0) << r.err;
    if (r.code != 0) return out;
    out.diagnosis = readJsonFile(dir + "/out/diagnosis.json");
    out.cause = out.diagnosis["verdict"]["cause"].get<std::string>();
    for (const auto& c : out.diagnosis["candidates"])
        if (c["id"] == out.cause) out.gain_pct = c["heldout_residual_gain_pct"].get<double>();
    std::cout << name << ": cause " << out.cause << ", gain " << out.gain_pct << " %\n"
              << out.diagnosis["candidates"].dump() << "\n"
              << out.diagnosis["verdict"].dump() << "\n";
    // FORKBENCH_KEEP_TEST_OUTPUT set: the dataset and the diagnosis stay for inspection.
    if (!std::getenv("FORKBENCH_KEEP_TEST_OUTPUT")) std::filesystem::remove_all(dir);
    return out;
}

void expectCause(const std::string& hidden, std::uint64_t seed) {
    const Diagnosed d = diagnoseHidden(hidden, hidden, seed);
    EXPECT_EQ(d.cause, hidden) << d.diagnosis.dump(1);
    EXPECT_GT(d.gain_pct, 0.0);
}

}  // namespace

TEST(DiagnosisHiddenEffect, BatteryRattle) { expectCause("battery_rattle", 11); }
TEST(DiagnosisHiddenEffect, RearBacklash) { expectCause("rear_backlash", 12); }
TEST(DiagnosisHiddenEffect, ChassisFlex) { expectCause("chassis_flex", 13); }
TEST(DiagnosisHiddenEffect, CarriageRebound) { expectCause("carriage_rebound", 14); }
TEST(DiagnosisHiddenEffect, TireProgressive) { expectCause("tire_progressive", 15); }
TEST(DiagnosisHiddenEffect, CabinMountNonlinear) { expectCause("cabin_mount_nonlinear", 16); }
TEST(DiagnosisHiddenEffect, ObstacleEdge) { expectCause("obstacle_edge", 17); }

TEST(DiagnosisHiddenEffect, NoEffectComesBackNone) {
    const Diagnosed d = diagnoseHidden("none", "", 18);
    EXPECT_EQ(d.cause, "none") << d.diagnosis.dump(1);
}

// The study's companion case: a base model imposing the road profile on the wheels (no
// lift-off) against data from the contact-driven truck names tyre_liftoff, and gains.
TEST(DiagnosisHiddenEffect, ImposedExcitationNamesTyreLiftoff) {
    const Diagnosed d = diagnoseHidden("imposed", "", 19, {"--excitation", "imposed"});
    EXPECT_EQ(d.cause, "tyre_liftoff") << d.diagnosis.dump(1);
    EXPECT_GT(d.gain_pct, 0.0);
}
