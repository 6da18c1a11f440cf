// The "calibration" section a calibrated vehicle file carries: the diagnosis refits what it
// identified (absolute bounds, its scales) and pools the rest for its control; a malformed
// section is an input error naming the file and the field.
#include "diagnosis/diagnosis_base_parameters.h"
#include "common/errors.h"

#include <gtest/gtest.h>

using namespace forkbench;

namespace {
nlohmann::json section() {
    return {{"calibration",
             {{"by", "forkbench calibrate"},
              {"objective", "record"},
              {"algorithm", "lm"},
              {"test", "bump"},
              {"parameters",
               {{{"name", "contact.front.ground.stiffness"}, {"value", 2e9}, {"lower", 1e8}, {"upper", 1e10},
                 {"scale", "log"}, {"identified", true}},
                {{"name", "mass.chassis.counterweight.x"}, {"value", -2.8}, {"lower", -3.0}, {"upper", -2.7},
                 {"scale", "linear"}, {"identified", false}}}}}}};
}
}  // namespace

TEST(VehicleCalibrationRecord, SplitsIdentifiedFromNotIdentified) {
    EXPECT_FALSE(readVehicleCalibrationRecord(nlohmann::json::object(), "v.json"));
    const auto r = readVehicleCalibrationRecord(section(), "v.json");
    ASSERT_TRUE(r);
    EXPECT_EQ(r->objective, "record");
    ASSERT_EQ(r->identified.parameters.size(), 1u);
    EXPECT_EQ(r->identified.parameters[0].name, "contact.front.ground.stiffness");
    EXPECT_DOUBLE_EQ(*r->identified.parameters[0].lower, 1e8);
    EXPECT_EQ(r->identified.parameters[0].scale, ParameterScale::Log);
    ASSERT_EQ(r->notIdentified.parameters.size(), 1u);
    EXPECT_EQ(r->notIdentified.parameters[0].scale, ParameterScale::Linear);
}

TEST(VehicleCalibrationRecord, MalformedSectionsNameFileAndField) {
    nlohmann::json bad = section();
    bad["calibration"]["parameters"][0]["lower"] = 1e11;  // above its upper bound
    try {
        readVehicleCalibrationRecord(bad, "v.json");
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("v.json"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("lower"), std::string::npos) << e.what();
    }
    bad = section();
    bad["calibration"]["parameters"][1].erase("identified");
    EXPECT_THROW(readVehicleCalibrationRecord(bad, "v.json"), InputError);
    bad = section();
    bad["calibration"]["parameters"][1]["scale"] = "cubic";
    EXPECT_THROW(readVehicleCalibrationRecord(bad, "v.json"), InputError);
}
