// Offending values quoted in input errors are cut to a readable length (common/message_text.h).
#include "tests/support/input_error_message.h"
#include "common/errors.h"
#include "common/json_input.h"
#include "common/message_text.h"

#include <gtest/gtest.h>

#include <string>

using namespace forkbench;

namespace {
const auto& messageOf = forkbench::testing_errors::inputErrorMessage;
}  // namespace

TEST(MessageText, ShortValuesAreQuotedWhole) {
    EXPECT_EQ(quoteForMessage("impact"), "\"impact\"");
    const std::string limit(kQuotedValueLimit, 'a');
    EXPECT_EQ(clipForMessage(limit), limit);
}

TEST(MessageText, LongValuesAreCutWithAnEllipsis) {
    const std::string clipped = clipForMessage(std::string(5000, 'x'));
    EXPECT_EQ(clipped.size(), kQuotedValueLimit);
    EXPECT_EQ(clipped.substr(clipped.size() - 3), "...");
}

TEST(MessageText, NoUtf8CharacterIsCutInTwo) {
    // "é" is two bytes: a cut at an odd byte would split one.
    std::string text = "a";
    for (int i = 0; i < 100; ++i) text += "\xC3\xA9";
    const std::string clipped = clipForMessage(text);
    EXPECT_LE(clipped.size(), kQuotedValueLimit);
    const std::string body = clipped.substr(0, clipped.size() - 3);
    EXPECT_EQ((body.size() - 1) % 2, 0u) << "whole two-byte characters after the 'a'";
}

TEST(MessageText, JsonReadersQuoteClippedValues) {
    const std::string huge(10000, 'q');
    const nlohmann::json j = {{"law", huge}, {"mass_kg", std::vector<double>(2000, 1.5)}, {huge, 1}};
    const JsonObject o(j, "vehicle.json", "bushings[0]");
    const std::string choice = messageOf([&] { o.getChoice("law", {"linear", "dead_band"}); });
    EXPECT_NE(choice.find("vehicle.json: bushings[0].law"), std::string::npos) << choice;
    EXPECT_NE(choice.find("qqq...\""), std::string::npos) << choice;
    EXPECT_NE(choice.find("linear, dead_band"), std::string::npos) << "the expected values stay: " << choice;
    EXPECT_LT(choice.size(), 200u) << choice;
    const std::string type = messageOf([&] { o.getNumber("mass_kg"); });
    EXPECT_NE(type.find("[1.5,1.5"), std::string::npos) << type;
    EXPECT_LT(type.size(), 200u) << type;
    o.getString("law");
    o.allow("mass_kg");
    const std::string unknown = messageOf([&] { o.rejectUnknownKeys(); });
    EXPECT_NE(unknown.find("unknown field"), std::string::npos) << unknown;
    EXPECT_LT(unknown.size(), 200u) << unknown;
}

TEST(MessageText, AMessageBecomesOneCsvCell) {
    EXPECT_EQ(asCsvCell("diverged at t = 4.6 s, tyre RL\npenetrates\r\n137 mm"), "diverged at t = 4.6 s; tyre RL;penetrates;;137 mm");
    EXPECT_EQ(asCsvCell(""), "");
}
