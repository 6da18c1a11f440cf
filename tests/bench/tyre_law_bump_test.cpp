// The bump test with each tyre law of the vehicle format: the bundled Traigo 80 with its
// tyre_contacts section swapped for the shipped LuGre (friction) or TMeasy (vertical)
// variant, read through the vehicle file like a user's truck. Whatever the law, the run
// keeps the physics the study describes: steady rolling on the static hub load, the front
// axle lifting off after the impact, a rebound above 1 g, hub peaks several times static.
#include "measurement/simulation.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace forkbench;

namespace {
const std::string kData = FORKBENCH_DATA_DIR;

/// A copy of the vehicle folder whose entry file names `contactsFile` for its tyre contacts.
std::string vehicleWithContacts(const std::string& contactsFile) {
    const std::filesystem::path dir = testing::TempDir() + "/forkbench_tyre_law_" + contactsFile;
    std::filesystem::remove_all(dir);
    std::filesystem::copy(kData + "/vehicles/traigo80", dir, std::filesystem::copy_options::recursive);
    nlohmann::json v = nlohmann::json::parse(std::ifstream(dir / "vehicle.json"));
    v["tyre_contacts"] = contactsFile;
    std::ofstream(dir / "vehicle.json") << v.dump(1);
    return (dir / "vehicle.json").string();
}

void expectBumpPattern(const std::string& contactsFile, const std::string& law) {
    const VehicleSpec v = readVehicleSpec(vehicleWithContacts(contactsFile));
    for (const auto& [axle, laws] : v.contacts) {
        ASSERT_TRUE(toString(laws.ground.friction_law) == law || toString(laws.ground.normal_law) == law) << axle;
    }
    TestDefinition t = readTestDefinition(kData + "/tests/traigo80-bump-11kmh");
    t.record_length_s = 2.6;  // front impact, flight, landing and rear impact
    SimulationOptions options;
    options.computeModes = false;
    const SimulationOutcome o = simulateBumpTest(v, t, options);

    const auto& hub = o.run.loads.get("hub_FL_Fmag").values;
    const double stat = o.run.statics.front().hubForce_N;
    EXPECT_NEAR(hub.front(), stat, 0.05 * stat) << law;
    double peak = 0;
    for (double f : hub) peak = std::max(peak, f);
    EXPECT_GT(peak, 2.0 * stat) << law;
    bool frontLifted = false;
    for (const auto& station : v.stations)
        if (station.axle == "front")
            for (const auto& [a, b] : findLiftoffIntervals(o.run.loads, station))
                frontLifted = frontLifted || (a > o.windows.frontImpact_s && a < o.windows.rearImpact_s && b > a);
    EXPECT_TRUE(frontLifted) << law;
    EXPECT_GT(o.pk1.value_mps2, v.gravity_mps2) << law;
}
}  // namespace

TEST(TyreLawBump, LugreGroundFriction) { expectBumpPattern("tyre-contacts-lugre.json", "lugre"); }

TEST(TyreLawBump, TmeasyGroundContact) { expectBumpPattern("tyre-contacts-tmeasy.json", "tmeasy"); }
