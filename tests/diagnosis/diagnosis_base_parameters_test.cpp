// The diagnosis's base parameters, read from the built-in data/diagnosis files: the ground
// contacts' stiffness per axle in every diagnosis, their damping after them in the full one,
// log-scaled between 0.1 and 10 times the vehicle file's value.
#include "diagnosis/diagnosis_base_parameters.h"

#include <gtest/gtest.h>

using namespace forkbench;

namespace {
std::vector<std::string> names(const CalibrationSpec& spec) {
    std::vector<std::string> out;
    for (const ParameterSpec& p : spec.parameters) out.push_back(p.name);
    return out;
}
}  // namespace

TEST(DiagnosisBaseParameters, FastFitsTheGroundStiffnessPerAxle) {
    EXPECT_EQ(names(diagnosisBaseParameters(true)),
              (std::vector<std::string>{"contact.front.ground.K", "contact.rear.ground.K"}));
}

TEST(DiagnosisBaseParameters, FullAddsTheGroundDampingPerAxleAfterThem) {
    EXPECT_EQ(names(diagnosisBaseParameters(false)),
              (std::vector<std::string>{"contact.front.ground.K", "contact.rear.ground.K",
                                        "contact.front.ground.Cmax", "contact.rear.ground.Cmax"}));
}

TEST(DiagnosisBaseParameters, LogScaledFactorsOfTheFilesValue) {
    const CalibrationSpec spec = diagnosisBaseParameters(false);
    EXPECT_EQ(spec.file, "diagnosis base parameters");
    for (const ParameterSpec& p : spec.parameters) {
        EXPECT_EQ(p.field, p.name);
        EXPECT_EQ(p.scale, ParameterScale::Log);
        EXPECT_FALSE(p.lower);
        EXPECT_FALSE(p.upper);
        ASSERT_TRUE(p.lowerFactor && p.upperFactor);
        EXPECT_EQ(*p.lowerFactor, 0.1);
        EXPECT_EQ(*p.upperFactor, 10.0);
    }
}
