#include "calibration/calibration_spec.h"
#include "common/errors.h"

#include <gtest/gtest.h>

#include <string>

using namespace forkbench;

namespace {

std::string specWith(const std::string& parameters, const std::string& extra = "") {
    return "{\"parameters\": [" + parameters + "]" + extra + "}";
}

/// The InputError message of reading `text` as "spec.json".
std::string errorOf(const std::string& text) {
    try {
        readCalibrationSpecText(text, "spec.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(CalibrationSpec, BundledSpecHasThePublishedTwentyUnknowns) {
    const CalibrationSpec s = readDefaultCalibrationSpec();
    ASSERT_EQ(s.parameters.size(), 20u);
    int contact = 0, hub = 0;
    for (const auto& p : s.parameters) {
        const ParameterName n = parseParameterName(p.name, "test");
        contact += n.kind == "contact";
        hub += n.kind == "hub" && n.term[1] == 't';
        EXPECT_EQ(p.scale, ParameterScale::Log) << p.name;
    }
    EXPECT_EQ(contact, 8);
    EXPECT_EQ(hub, 12);
    EXPECT_DOUBLE_EQ(s.tolerances.pk1_pct, 10);
    EXPECT_DOUBLE_EQ(s.tolerances.pk2_pct, 10);
    EXPECT_DOUBLE_EQ(s.tolerances.pitch_pct, 5);
}

TEST(CalibrationSpec, ReadsBoundsFactorsAndSettings) {
    const CalibrationSpec s = readCalibrationSpecText(
        specWith(R"({"name": "contact.front.ground.K", "lower_factor": 0.5, "upper_factor": 4},
                   {"name": "hub.rear.Ctz", "lower": 1e4, "upper": 1e6, "scale": "linear"})",
                 R"(, "optimiser": {"max_evaluations": 12, "seed": 7}, "signal": {"channels": ["FL_az"]})"),
        "spec.json");
    ASSERT_EQ(s.parameters.size(), 2u);
    EXPECT_DOUBLE_EQ(*s.parameters[0].lowerFactor, 0.5);
    EXPECT_DOUBLE_EQ(*s.parameters[0].upperFactor, 4);
    EXPECT_DOUBLE_EQ(*s.parameters[1].lower, 1e4);
    EXPECT_EQ(s.parameters[1].scale, ParameterScale::Linear);
    EXPECT_EQ(s.optimiser.maxEvaluations, 12);
    EXPECT_EQ(s.optimiser.seed, 7u);
    EXPECT_EQ(s.signal.channels, std::vector<std::string>{"FL_az"});
}

TEST(CalibrationSpec, LowerAboveUpperNamesFileFieldAndValues) {
    const std::string e = errorOf(specWith(R"({"name": "hub.front.Ktz", "lower": 5e7, "upper": 1e7})"));
    EXPECT_NE(e.find("spec.json: parameters[0].lower"), std::string::npos) << e;
    EXPECT_NE(e.find("5e+07"), std::string::npos) << e;
    const std::string f =
        errorOf(specWith(R"({"name": "hub.front.Ktz", "lower_factor": 3, "upper_factor": 2})"));
    EXPECT_NE(f.find("parameters[0].lower_factor"), std::string::npos) << f;
}

TEST(CalibrationSpec, UnknownParameterNameIsRejectedWithTheGrammar) {
    const std::string e =
        errorOf(specWith(R"({"name": "contact.front.road.K", "lower_factor": 0.5, "upper_factor": 2})"));
    EXPECT_NE(e.find("spec.json: parameters[0].name"), std::string::npos) << e;
    EXPECT_NE(e.find("contact.front.road.K"), std::string::npos) << e;
    EXPECT_NE(errorOf(specWith(R"({"name": "hub.front.Kxx", "lower": 1, "upper": 2})")).find("unknown parameter"),
              std::string::npos);
}

TEST(CalibrationSpec, UnknownKeysAreTypos) {
    EXPECT_NE(errorOf(specWith(R"({"name": "hub.front.Ktz", "lower": 1, "upper": 2, "uper": 3})"))
                  .find("parameters[0].uper: unknown field"),
              std::string::npos);
    EXPECT_NE(errorOf(specWith(R"({"name": "hub.front.Ktz", "lower": 1, "upper": 2})", R"(, "optimizer": {})"))
                  .find("spec.json: optimizer: unknown field"),
              std::string::npos);
    EXPECT_NE(errorOf(specWith(R"({"name": "hub.front.Ktz", "lower": 1, "upper": 2})",
                               R"(, "optimiser": {"max_evals": 3})"))
                  .find("optimiser.max_evals: unknown field"),
              std::string::npos);
}

TEST(CalibrationSpec, BoundsGivenTwiceOrNotAtAllAndDuplicates) {
    EXPECT_NE(errorOf(specWith(R"({"name": "hub.front.Ktz", "lower": 1, "lower_factor": 0.5, "upper": 2})"))
                  .find("not both"),
              std::string::npos);
    EXPECT_NE(errorOf(specWith(R"({"name": "hub.front.Ktz", "lower": 1})")).find("parameters[0].upper"),
              std::string::npos);
    EXPECT_NE(errorOf(specWith(R"({"name": "hub.front.Ktz", "lower": 1, "upper": 2},
                                  {"name": "hub.front.Ktz", "lower": 1, "upper": 2})"))
                  .find("duplicate parameter"),
              std::string::npos);
    EXPECT_NE(errorOf("{\"parameters\": []}").find("at least one parameter"), std::string::npos);
    EXPECT_NE(errorOf("{\"parameters\": [").find("not valid JSON"), std::string::npos);
}

TEST(CalibrationSpec, MassAndLawTermsFollowTheGrammar) {
    const CalibrationSpec s = readCalibrationSpecText(
        specWith(R"({"name": "mass.chassis.counterweight.x", "lower": -2.9, "upper": -2.6},
                   {"name": "mass.chassis.Iyy_scale", "lower_factor": 0.7, "upper_factor": 1.3},
                   {"name": "contact.front.ground.stiffness", "lower_factor": 0.5, "upper_factor": 2},
                   {"name": "contact.rear.ground.sigma0", "lower_factor": 0.5, "upper_factor": 2})"),
        "spec.json");
    EXPECT_EQ(s.parameters[0].scale, ParameterScale::Linear);
    EXPECT_EQ(s.parameters[1].scale, ParameterScale::Log);
    const ParameterName n = parseParameterName("mass.chassis.counterweight.z", "test");
    EXPECT_EQ(n.kind, "mass");
    EXPECT_EQ(n.body, "chassis");
    EXPECT_EQ(n.part, "counterweight");
    EXPECT_EQ(n.term, "z");
    EXPECT_TRUE(n.isPosition());
    EXPECT_FALSE(parseParameterName("mass.chassis.Ixx_scale", "test").isPosition());
    for (const char* bad : {"mass.chassis.x", "mass.chassis.counterweight.Iyy_scale", "mass.chassis.counterweight.y",
                            "contact.front.ground.a3"})
        EXPECT_NE(errorOf(specWith(std::string("{\"name\": \"") + bad + "\", \"lower\": 1, \"upper\": 2}"))
                      .find("unknown parameter"),
                  std::string::npos)
            << bad;
}

TEST(CalibrationSpec, PositionsTakeAbsoluteBoundsOrOffsetsNeverFactorsOrLog) {
    std::string e = errorOf(specWith(R"({"name": "mass.chassis.counterweight.x", "lower_factor": 0.9, "upper": -2})"));
    EXPECT_NE(e.find("spec.json: parameters[0].lower_factor: \"mass.chassis.counterweight.x\" is a position"),
              std::string::npos)
        << e;
    e = errorOf(specWith(R"({"name": "mass.chassis.counterweight.x", "lower": -3, "upper": -2, "scale": "log"})"));
    EXPECT_NE(e.find("parameters[0].scale"), std::string::npos) << e;
    e = errorOf(specWith(R"({"name": "hub.front.Ktz", "lower_offset": -1, "upper": 2})"));
    EXPECT_NE(e.find("parameters[0].lower_offset: offsets are for positions"), std::string::npos) << e;
    e = errorOf(specWith(R"({"name": "mass.chassis.counterweight.x", "lower_offset": 0.1, "upper_offset": -0.1})"));
    EXPECT_NE(e.find("lower_offset 0.1 is greater than upper_offset -0.1"), std::string::npos) << e;
    const CalibrationSpec s = readCalibrationSpecText(
        specWith(R"({"name": "mass.chassis.counterweight.z", "lower_offset": -0.1, "upper_offset": 0.05})"), "spec.json");
    EXPECT_DOUBLE_EQ(*s.parameters[0].lowerOffset, -0.1);
    EXPECT_DOUBLE_EQ(*s.parameters[0].upperOffset, 0.05);
}
