#include "tests/support/input_error_message.h"
#include "common/errors.h"
#include "common/json_input.h"

#include <gtest/gtest.h>

using forkbench::InputError;
using forkbench::JsonObject;

namespace {
const auto& messageOf = forkbench::testing_errors::inputErrorMessage;
}  // namespace

TEST(JsonObject, MissingFieldNamesFileAndPath) {
    const auto j = nlohmann::json::parse(R"({"body": {"name": "chassis"}})");
    JsonObject root(j, "vehicle.json", "");
    const JsonObject body = root.getObject("body");
    const std::string msg = messageOf([&] { body.getPositive("mass_kg"); });
    EXPECT_NE(msg.find("vehicle.json"), std::string::npos);
    EXPECT_NE(msg.find("body.mass_kg"), std::string::npos);
    EXPECT_NE(msg.find("missing"), std::string::npos);
}

TEST(JsonObject, NegativeValueQuotedWithExpectation) {
    const auto j = nlohmann::json::parse(R"({"mass_kg": -3.5})");
    JsonObject o(j, "v.json", "bodies[1]");
    const std::string msg = messageOf([&] { o.getPositive("mass_kg"); });
    EXPECT_NE(msg.find("bodies[1].mass_kg"), std::string::npos);
    EXPECT_NE(msg.find("-3.5"), std::string::npos);
    EXPECT_NE(msg.find("greater than zero"), std::string::npos);
}

TEST(JsonObject, RangeAndTypeErrors) {
    const auto j = nlohmann::json::parse(R"({"mu": 3.0, "name": 4, "v": [1, 2]})");
    JsonObject o(j, "f.json", "");
    EXPECT_NE(messageOf([&] { o.getNumber("mu", 0.0, 2.0); }).find("outside the expected range [0, 2]"),
              std::string::npos);
    EXPECT_NE(messageOf([&] { o.getString("name"); }).find("expected a string"), std::string::npos);
    EXPECT_NE(messageOf([&] { o.getVec3("v"); }).find("expected 3 numbers"), std::string::npos);
}

TEST(JsonObject, UnknownKeyIsATypo) {
    const auto j = nlohmann::json::parse(R"({"mass_kg": 1.0, "mas_kg": 2.0})");
    JsonObject o(j, "f.json", "bodies[0]");
    o.getPositive("mass_kg");
    const std::string msg = messageOf([&] { o.rejectUnknownKeys(); });
    EXPECT_NE(msg.find("bodies[0].mas_kg"), std::string::npos);
    EXPECT_NE(msg.find("unknown field"), std::string::npos);
}

TEST(JsonObject, DefaultsApplyOnlyWhenAbsent) {
    const auto j = nlohmann::json::parse(R"({"a": 2.0})");
    JsonObject o(j, "f.json", "");
    EXPECT_DOUBLE_EQ(o.getPositive("a", 5.0), 2.0);
    EXPECT_DOUBLE_EQ(o.getPositive("b", 5.0), 5.0);
    EXPECT_NO_THROW(o.rejectUnknownKeys());
}
