// A plan's errors name the file, the field and the value; a design expands to its cases.
#include "campaign/campaign_plan.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "tests/scratch_dir.h"
#include "tests/support/model_dataset.h"

#include <gtest/gtest.h>

using namespace forkbench;

namespace {

struct CampaignPlanFile : testing::Test {
    std::filesystem::path dir = testing_scratch::freshScratchDir("campaign_plan", true);
    void TearDown() override { std::filesystem::remove_all(dir); }
    std::string write(const std::string& text) {
        const std::string file = (dir / "plan.json").string();
        writeFileAtomically(file, text);
        return file;
    }
    std::string casesPlan(const std::string& caseFields) {
        return R"({"cases": [{"vehicle": ")" + synthetic::kBundledVehicle + R"(", "test": ")" + synthetic::kBundledDataset +
               "\"" + caseFields + "}]}";
    }
    /// The message of the InputError reading `text` throws.
    std::string error(const std::string& text) {
        const std::string file = write(text);
        try {
            readCampaignPlan(file);
        } catch (const InputError& e) {
            return e.what();
        }
        ADD_FAILURE() << "no error for " << text;
        return "";
    }
};

}  // namespace

TEST_F(CampaignPlanFile, CasesKeepTheirNamesOverridesAndTestFields) {
    const CampaignPlan p = readCampaignPlan(write(casesPlan(R"(, "name": "slow", "overrides": {"speed_kmh": 6, "hub.front.Ktz": 1e8})")));
    ASSERT_EQ(p.cases.size(), 1u);
    EXPECT_EQ(p.cases[0].id, "slow");
    ASSERT_EQ(p.cases[0].overrides.size(), 1u);
    EXPECT_EQ(p.cases[0].overrides[0].name, "hub.front.Ktz");
    ASSERT_EQ(p.cases[0].testOverrides.size(), 1u);
    EXPECT_EQ(p.cases[0].testOverrides[0].value, 6.0);
    EXPECT_EQ(p.inputNames.size(), 2u);
}

TEST_F(CampaignPlanFile, ADesignSpansItsBoundsAndNumbersItsCases) {
    const CampaignPlan p = readCampaignPlan(write(R"({"design": {"method": "grid", "samples": 3, "vehicle": ")" +
                                                  synthetic::kBundledVehicle + R"(", "test": ")" + synthetic::kBundledDataset +
                                                  R"(", "parameters": [{"name": "speed_kmh", "lower": 6, "upper": 14},
                                                   {"name": "hub.rear.Ktz", "lower": 1e7, "upper": 5e7}]}})"));
    ASSERT_EQ(p.cases.size(), 9u);
    EXPECT_EQ(p.cases[0].id, "case_1");
    EXPECT_EQ(p.cases[8].testOverrides[0].value, 14.0);
    EXPECT_EQ(p.cases[8].overrides[0].value, 5e7);
    EXPECT_EQ(p.cases[4].testOverrides[0].value, 10.0);
    EXPECT_EQ(p.method, "grid");
}

TEST_F(CampaignPlanFile, ErrorsNameTheFileTheFieldAndTheValue) {
    struct Case {
        std::string text, expected;
    };
    const std::string v = synthetic::kBundledVehicle, t = synthetic::kBundledDataset;
    const std::vector<Case> cases = {
        {R"({"cases": []})", "cases: the list is empty"},
        {R"({"cases": [{"vehicle": "nowhere.json", "test": ")" + t + R"("}]})", "cases[0].vehicle: no such vehicle file"},
        {R"({"cases": [{"vehicle": ")" + v + R"(", "test": "/tmp"}]})", "cases[0].test: /tmp holds no test.json"},
        {casesPlan(R"(, "name": "a b")"), "cases[0].name: \"a b\": a case name takes letters"},
        {casesPlan(R"(, "speed": 6)"), "cases[0].speed"},
        {casesPlan(R"(, "sections": {"bodies": "x.json"})"), "cases[0].sections.bodies: not a replaceable section"},
        {casesPlan(R"(, "sections": {"tyre_contacts": "none.json"})"), "cases[0].sections.tyre_contacts: no such file"},
        {casesPlan(R"(, "overrides": {"hub.front.Ktz": "stiff"})"), "cases[0].overrides.hub.front.Ktz"},
        {R"({"cases": [{"vehicle": ")" + v + R"(", "test": ")" + t + R"(", "name": "x"}, {"vehicle": ")" + v +
             R"(", "test": ")" + t + R"(", "name": "x"}]})",
         "cases[1].name: \"x\" names an earlier case too"},
        {R"({"design": {"method": "lhs", "samples": 4, "vehicle": ")" + v + R"(", "test": ")" + t +
             R"(", "parameters": [{"name": "speed_kmh", "lower": 9, "upper": 9}]}})",
         "design.parameters[0].upper: 9 must be above lower 9"},
        {R"({"design": {"method": "grid", "samples": 400, "vehicle": ")" + v + R"(", "test": ")" + t +
             R"(", "parameters": [{"name": "speed_kmh", "lower": 6, "upper": 9}, {"name": "hub.rear.Ktz", "lower": 1, "upper": 2}]}})",
         "design.samples: 400^2 grid points, at most 100000"},
        {R"({"design": {"method": "halton", "samples": 4, "vehicle": ")" + v + R"(", "test": ")" + t +
             R"(", "parameters": [{"name": "speed_kmh", "lower": 6, "upper": 9}]}})",
         "design.method"},
    };
    for (const Case& c : cases) {
        const std::string message = error(c.text);
        EXPECT_NE(message.find("plan.json"), std::string::npos) << message;
        EXPECT_NE(message.find(c.expected), std::string::npos) << "expected \"" << c.expected << "\" in: " << message;
    }
    const std::string both = error(R"({"cases": [{"vehicle": ")" + v + R"(", "test": ")" + t + R"("}], "design": {}})");
    EXPECT_NE(both.find("either \"cases\" or \"design\", not both"), std::string::npos) << both;
}

TEST(BundledCampaignPlan, TheSpeedCampaignHasFourSpeedsOnThreeTyreLaws) {
    const CampaignPlan p = readCampaignPlan(std::string(FORKBENCH_DATA_DIR) + "/campaigns/traigo80-speed-campaign.json");
    ASSERT_EQ(p.cases.size(), 12u);
    EXPECT_EQ(p.inputNames, (std::vector<std::string>{"speed_kmh"}));
    int lugre = 0, tmeasy = 0;
    for (const CampaignCase& c : p.cases)
        if (c.sections.count("tyre_contacts")) (c.sections.at("tyre_contacts") == "tyre-contacts-lugre.json" ? lugre : tmeasy)++;
    EXPECT_EQ(lugre, 4);
    EXPECT_EQ(tmeasy, 4);
}

TEST(BundledCampaignPlan, TheSensitivityStudyIsASaltelliDesignOfFiveTerms) {
    const CampaignPlan p = readCampaignPlan(std::string(FORKBENCH_DATA_DIR) + "/campaigns/traigo80-sensitivity-campaign.json");
    EXPECT_EQ(p.method, "saltelli");
    ASSERT_EQ(p.sensitivity.parameters.size(), 5u);
    EXPECT_EQ(p.cases.size(), 16u * (5 + 2));
    EXPECT_EQ(p.inputNames, p.sensitivity.parameters);
    // Within a block, A with parameter 3 from B differs from A in parameter 3 only.
    const CampaignCase& a = p.cases[7], &ab3 = p.cases[7 + 2 + 2];
    for (std::size_t i = 0; i < 5; ++i)
        if (i == 2) EXPECT_NE(a.overrides[i].value, ab3.overrides[i].value);
        else EXPECT_EQ(a.overrides[i].value, ab3.overrides[i].value);
}
