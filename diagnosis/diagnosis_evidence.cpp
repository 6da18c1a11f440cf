#include "diagnosis/diagnosis_evidence.h"
#include "diagnosis/diagnosis_settings.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

namespace {

constexpr const DiagnosisSettings& kS = kDiagnosisSettings;

/// Channels the verdict improves most on held-out data.
void channelLines(std::vector<std::string>& out, const DiagnosisData& data, const Assessment& base,
                  const Assessment& v) {
    std::vector<std::pair<double, std::size_t>> drops;
    for (std::size_t c = 0; c < data.channels.size(); ++c)
        drops.push_back({v.heldoutChannelRms[c] - base.heldoutChannelRms[c], c});
    std::sort(drops.begin(), drops.end());
    for (std::size_t i = 0; i < static_cast<std::size_t>(kS.evidenceChannels) && i < drops.size() && drops[i].first < 0;
         ++i) {
        const std::size_t c = drops[i].second;
        out.push_back("held-out " + data.channels[c] + " residual " + numberText(base.heldoutChannelRms[c]) + " -> " +
                      numberText(v.heldoutChannelRms[c]) + " m/s^2");
    }
}

/// Symptoms of the base model the verdict removes (keeps at most explainedFraction of).
void explainedLines(std::vector<std::string>& out, const Assessment& base, const Assessment& v) {
    std::vector<std::pair<double, std::size_t>> explained;
    for (std::size_t i = 0; i < base.symptoms.size() && i < v.symptoms.size(); ++i) {
        const Symptom& b = base.symptoms[i];
        const Symptom& e = v.symptoms[i];
        if (b.name != e.name || b.channel != e.channel || b.unit != e.unit || b.name == "unexplained_spectral_line")
            continue;
        if (std::abs(e.value) <= kS.explainedFraction * std::abs(b.value) && std::abs(b.value) > 0)
            explained.push_back({-(std::abs(b.value) - std::abs(e.value)), i});
    }
    std::sort(explained.begin(), explained.end());
    for (std::size_t i = 0; i < static_cast<std::size_t>(kS.evidenceSymptoms) && i < explained.size(); ++i) {
        const Symptom& b = base.symptoms[explained[i].second];
        const Symptom& e = v.symptoms[explained[i].second];
        out.push_back("explains " + b.name + " on " + b.channel + ": " + numberText(b.value) + " -> " +
                      numberText(e.value) + " " + b.unit);
    }
}

}  // namespace

std::vector<Symptom> reportedSymptoms(const DiagnosisData& data, const Assessment& base,
                                      const SignalFeatures* measured) {
    std::vector<Symptom> symptoms = base.symptoms;
    for (const Symptom& s : runScatterSymptoms(data)) symptoms.push_back(s);
    if (measured) {
        symptoms.push_back({"pk1_error", "FL_az", base.outcome.pk1.value_mps2 - measured->pk1.value_mps2, "m/s^2"});
        symptoms.push_back({"pk2_error", "FL_az", base.outcome.pk2.value_mps2 - measured->pk2.value_mps2, "m/s^2"});
        if (std::isfinite(base.outcome.pitchModal_hz))
            symptoms.push_back({"pitch_error", "FL_az", base.outcome.pitchModal_hz - measured->pitch.pitch_hz, "Hz"});
    }
    return symptoms;
}

std::vector<std::string> evidenceLines(const DiagnosisData& data, const Assessment& base, const Assessment* verdict,
                                       const Assessment* best, double tCritical, double nEff) {
    std::vector<std::string> out;
    const double baseRms = std::sqrt(base.heldoutMs);
    if (verdict) {
        const Assessment& v = *verdict;
        out.push_back("held-out residual (average of the " + std::to_string(data.heldoutRuns.size()) +
                      " even runs, not fitted): " + numberText(baseRms) + " -> " + numberText(std::sqrt(v.heldoutMs)) +
                      " m/s^2 RMS, gain " + numberText(v.gain_pct) + " %");
        out.push_back("per held-out run gain " + numberText(v.runs.gain_pct.mean) + " +- " +
                      numberText(v.runs.gain_pct.standardError) + " % (mean +- standard error over " + std::to_string(v.runMs.size()) +
                      " runs); mean square lowered by " + numberText(v.runs.reduction.mean) + " +- " +
                      numberText(v.runs.reduction.standardError) + " (m/s^2)^2, t = " + numberText(v.runs.t) + " > " +
                      numberText(tCritical));
        out.push_back("BIC " + criterionText(v.criterion) + " vs base " + criterionText(base.criterion) + " with " +
                      std::to_string(v.model->addedParameterCount()) + " added parameter(s), N = " + numberText(nEff));
        if (v.signature)
            out.push_back("in its signature (" + v.signature->bandText + " on " + std::to_string(v.signature->channels.size()) +
                          " channels, " + numberText(v.signature->windowSeconds) + " s): held-out " +
                          numberText(v.checks.signature.baseRms) + " -> " + numberText(v.checks.signature.candidateRms) +
                          " m/s^2, gain " + numberText(v.checks.signature.gain_pct) + " %");
        if (v.checks.control.available)
            out.push_back("beats its control " + v.checks.control.id + " (as many free base terms): held-out " +
                          numberText(v.checks.control.controlHeldoutRms) + " vs " + numberText(std::sqrt(v.heldoutMs)) +
                          " m/s^2");
        channelLines(out, data, base, v);
        explainedLines(out, base, v);
    } else if (best) {
        out.push_back("no candidate earns its parameters and shows its own physics on the held-out even runs: the "
                      "lowest BIC, " + best->id + ", gains " +
                      numberText(best->gain_pct) + " % (per run " + numberText(best->runs.gain_pct.mean) + " +- " +
                      numberText(best->runs.gain_pct.standardError) + " %, t = " + numberText(best->runs.t) +
                      "), BIC " + criterionText(best->criterion) + " vs base " + criterionText(base.criterion));
        for (const std::string& why :
             statisticalShortfalls(verdictNumbers(*best), {kS.minimumGain_pct, tCritical}, base.criterion))
            out.push_back(best->id + ": " + why);
        for (const std::string& why : best->checks.reasons()) out.push_back(best->id + ": " + why);
    } else {
        out.push_back("no candidate extension could be evaluated");
    }
    return out;
}

}  // namespace forkbench
