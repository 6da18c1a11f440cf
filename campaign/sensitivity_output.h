#pragma once
/// sensitivity.json of a Saltelli design (campaign_plan.h, sobol_indices.h): for each of the
/// table's headline results the Sobol first-order and total indices of every sampled
/// parameter with their 95 % bootstrap intervals.
#include "campaign/campaign_plan.h"
#include "common/test_definition.h"
#include "reports/sensitivity_report.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

/// The headline results of sensitivityOutputs() (reports/sensitivity_report.h) among a test
/// kind's table columns (case_results.h): the outputs a campaign of that kind analyses.
std::vector<SensitivityOutput> campaignSensitivityOutputs(TestKind kind);

/// @param outputs  the outputs analysed (campaignSensitivityOutputs)
/// @param values  per case (plan order), per entry of `outputs`; NaN where a case failed or
/// has no value (the line not identified): that base sample's block is left out.
/// An output that cannot be analysed (no variance, too few complete blocks) gets its reason
/// instead of indices.
nlohmann::json sensitivityJson(const CampaignPlan& plan, const std::vector<SensitivityOutput>& outputs,
                               const std::vector<std::vector<double>>& values);

}  // namespace forkbench
