#pragma once
/// sensitivity.json of a Saltelli design (campaign_plan.h, sobol_indices.h): for each of the
/// table's headline results the Sobol first-order and total indices of every sampled
/// parameter with their 95 % bootstrap intervals.
#include "campaign/campaign_plan.h"
#include "reports/sensitivity_report.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace forkbench {

/// @param values  per case (plan order), per sensitivityOutputs() entry
/// (reports/sensitivity_report.h); NaN where a case
/// failed or has no value (the line not identified): that base sample's block is left out.
/// An output that cannot be analysed (no variance, too few complete blocks) gets its reason
/// instead of indices.
nlohmann::json sensitivityJson(const CampaignPlan& plan, const std::vector<std::vector<double>>& values);

}  // namespace forkbench
