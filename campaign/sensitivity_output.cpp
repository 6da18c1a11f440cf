#include "campaign/sensitivity_output.h"

#include "campaign/case_results.h"
#include "campaign/sobol_indices.h"
#include "common/errors.h"

namespace forkbench {

std::vector<SensitivityOutput> campaignSensitivityOutputs(TestKind kind) {
    const std::vector<std::string>& columns = caseResultColumns(kind);
    std::vector<SensitivityOutput> out;
    for (const SensitivityOutput& o : sensitivityOutputs())
        if (std::find(columns.begin(), columns.end(), o.column) != columns.end()) out.push_back(o);
    return out;
}

nlohmann::json sensitivityJson(const CampaignPlan& plan, const std::vector<SensitivityOutput>& outputList,
                               const std::vector<std::vector<double>>& values) {
    const SensitivityStudy& study = plan.sensitivity;
    const int p = static_cast<int>(study.parameters.size());
    nlohmann::json outputs = nlohmann::json::object();
    for (std::size_t k = 0; k < outputList.size(); ++k) {
        std::vector<double> f;
        for (const std::vector<double>& row : values) f.push_back(row.at(k));
        nlohmann::json entry;
        try {
            const SobolIndices s = estimateSobolIndices(f, p, study.bootstrapResamples, study.seed);
            nlohmann::json parameters = nlohmann::json::array();
            for (int i = 0; i < p; ++i) {
                const SobolIndex& a = s.first[static_cast<std::size_t>(i)];
                const SobolIndex& b = s.total[static_cast<std::size_t>(i)];
                parameters.push_back({{"parameter", study.parameters[static_cast<std::size_t>(i)]},
                                      {"first_order", a.value},
                                      {"first_order_ci95", {a.lower, a.upper}},
                                      {"total", b.value},
                                      {"total_ci95", {b.lower, b.upper}}});
            }
            entry = {{"variance", s.variance}, {"base_samples_used", s.baseSamplesUsed}, {"parameters", parameters}};
        } catch (const InputError& e) {
            entry = {{"error", e.what()}};
        }
        outputs[outputList[k].column] = entry;
    }
    return {{"method",
             "Sobol indices from Saltelli's design (N (p + 2) runs on a 2p-dimensional Sobol sequence): first order "
             "by Saltelli et al. (2010), total by Jansen (1999), 95 % intervals as bootstrap percentiles over the base "
             "samples; a base sample with a failed or missing run is left out whole"},
            {"plan", plan.file},
            {"parameters", study.parameters},
            {"base_samples", study.baseSamples},
            {"runs", values.size()},
            {"bootstrap_resamples", study.bootstrapResamples},
            {"seed", study.seed},
            {"outputs", outputs}};
}

}  // namespace forkbench
