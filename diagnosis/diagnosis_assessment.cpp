#include "diagnosis/diagnosis_assessment.h"
#include "diagnosis/diagnosis_settings.h"

namespace forkbench {

void assess(Assessment& a, const DiagnosisData& d) {
    SimulationOptions options;
    options.computeModes = true;
    options.maxModeFrequency_hz = kDiagnosisSettings.maxModeFrequency_hz;
    a.outcome = simulateBumpTest(a.model->vehicle(a.fit.physical), d.test, options);
    const TimeHistory& s = a.outcome.run.channels;
    a.bands = modelBands(d, s);
    const BandSplit& bands = a.bands;
    a.heldoutMs = bandResidualMeanSquare(d, bands, d.heldoutBands);
    a.heldoutChannelRms = bandResidualChannelRms(d, bands, d.heldoutBands);
    a.runMs.clear();
    for (const BandSplit& r : d.heldoutRunBands) a.runMs.push_back(bandResidualMeanSquare(d, bands, r));
    a.symptoms = analyseResiduals(d, s, a.outcome.modes);
    a.k = static_cast<int>(a.model->parameters().size());
}

VerdictNumbers verdictNumbers(const Assessment& a) { return {a.criterion, a.gain_pct, a.runs.t, a.checks.pass()}; }

}  // namespace forkbench
