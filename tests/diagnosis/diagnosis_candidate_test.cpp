// A diagnosis candidate's optimiser coordinates and its screening design: what the local
// fit may reach from where (diagnosis_candidate.h).
#include "diagnosis/diagnosis_candidate.h"
#include "calibration/calibration_spec.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace forkbench;

namespace {

const std::string kVehicle = std::string(FORKBENCH_DATA_DIR) + "/vehicles/traigo80/vehicle.json";

/// The diagnosis's --fast base parameters: the ground-contact stiffness per axle, 0.1x-10x.
CalibrationSpec groundStiffness() {
    return readCalibrationSpecText(R"({"parameters": [
        {"name": "contact.front.ground.K", "lower_factor": 0.1, "upper_factor": 10},
        {"name": "contact.rear.ground.K", "lower_factor": 0.1, "upper_factor": 10}]})",
                                   "spec.json");
}

std::size_t indexOf(const CandidateModel& m, const std::string& name) {
    for (std::size_t i = 0; i < m.parameters().size(); ++i)
        if (m.parameters()[i].name == name) return i;
    ADD_FAILURE() << "no parameter " << name;
    return 0;
}

}  // namespace

TEST(DiagnosisCandidate, WarmBaseCoordinatesMoveByAFiftiethOfTheExtensionsOwn) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const ParameterMap map(groundStiffness(), v);
    const double K0 = map.initialPhysical()[0];
    const CandidateModel base(v, map, map.initialPhysical(), "");
    // The base model: z = ln(K / K0).
    EXPECT_NEAR(base.toPhysical({std::log(2.0), 0.0})[0], 2 * K0, 1e-6 * K0);

    const std::vector<double> warm = {1.1 * K0, 0.9 * map.initialPhysical()[1]};
    const CandidateModel battery(v, map, warm, "battery_rattle");
    ASSERT_EQ(battery.addedParameterCount(), 4);
    const std::size_t gap = indexOf(battery, "battery_rattle.gap_m");
    const std::size_t k = indexOf(battery, "battery_rattle.support_stiffness_N_per_m");
    std::vector<double> z(battery.parameters().size(), 0.0);
    EXPECT_EQ(battery.toPhysical(z), battery.initialPhysical());
    EXPECT_DOUBLE_EQ(battery.initialPhysical()[0], warm[0]);
    // COBYLA's first step (0.5): 1 % on a warm base stiffness, 0.5 in ln on the battery's,
    // an eighth of the play's 0..20 mm range.
    z[0] = 0.5;
    z[k] = 0.5;
    z[gap] = 0.5;
    const std::vector<double> x = battery.toPhysical(z);
    EXPECT_NEAR(x[0], warm[0] * std::exp(0.01), 1e-9 * K0);
    EXPECT_NEAR(x[k], battery.initialPhysical()[k] * std::exp(0.5), 1.0);
    EXPECT_NEAR(x[gap], battery.initialPhysical()[gap] + 0.02 / 8, 1e-12);
    const std::vector<double> back = battery.toOptimiser(x);
    for (std::size_t i = 0; i < z.size(); ++i) EXPECT_NEAR(back[i], z[i], 1e-9) << battery.parameters()[i].name;
    // The bounds in the same coordinates: 0.1x..10x of the file's K around the warm 1.1x.
    EXPECT_NEAR(battery.lowerBounds()[0], std::log(0.1 / 1.1) / 0.02, 1e-9);
    EXPECT_NEAR(battery.upperBounds()[0], std::log(10 / 1.1) / 0.02, 1e-9);
    EXPECT_NEAR(battery.toPhysical({-1e4, 0, 0, 0, 0, 0})[0], 0.1 * K0, 1e-6 * K0);  // clamped
}

TEST(DiagnosisCandidate, ScreeningTriesEachEighthAtTheWarmAndAtTheFilesBaseValues) {
    const VehicleSpec v = readVehicleSpec(kVehicle);
    const ParameterMap map(groundStiffness(), v);
    const std::vector<double> file = map.initialPhysical();
    const std::vector<double> warm = {0.94 * file[0], 0.95 * file[1]};
    EXPECT_EQ(screeningDesign(CandidateModel(v, map, file, "")).size(), 1u);  // the base model: its start

    const CandidateModel battery(v, map, warm, "battery_rattle");
    const std::vector<std::vector<double>> design = screeningDesign(battery);
    ASSERT_EQ(design.size(), 4u + 12u * 4u);
    for (double zi : design[0]) EXPECT_EQ(zi, 0.0);  // the neutral warm start first
    const std::size_t k = indexOf(battery, "battery_rattle.support_stiffness_N_per_m");
    int atWarm = 0, atFile = 0;
    bool softAtFile = false;
    for (const auto& z : design) {
        const std::vector<double> x = battery.toPhysical(z);
        const bool isFile = std::abs(x[0] / file[0] - 1) < 1e-9 && std::abs(x[1] / file[1] - 1) < 1e-9;
        const bool isWarm = std::abs(x[0] / warm[0] - 1) < 1e-9 && std::abs(x[1] / warm[1] - 1) < 1e-9;
        atFile += isFile;
        atWarm += isWarm;
        EXPECT_TRUE(isFile || isWarm);
        // Away from neutral, at most one added parameter differs from the typical effect.
        int offTypical = 0;
        for (std::size_t i = 2; i < x.size(); ++i)
            offTypical += std::abs(x[i] - battery.parameters()[i].catalogueDefault) > 1e-9 * (1 + std::abs(x[i]));
        if (offTypical != 4) {
            EXPECT_LE(offTypical, 1);
        }
        // The soft flange (geometric first quartile of 1e6..1e9 N/m: 5.6e6) on the file's tyres.
        softAtFile = softAtFile || (isFile && std::abs(x[k] / (1e6 * std::pow(1e3, 0.25)) - 1) < 1e-9);
    }
    EXPECT_EQ(atWarm, 26);
    EXPECT_EQ(atFile, 26);
    EXPECT_TRUE(softAtFile);
}
