#pragma once
/// Residual analysis: what a model gets wrong against the measured average, as named
/// symptoms with numbers (diagnosis.json "symptoms"). Every measure is computed the same
/// way for any model, so the diagnosis can say which symptoms an extension removes.
///
///   residual_rms               RMS of (model - measured) on the diagnosis window, per channel
///   peak_error                 max |model| - max |measured| on the window, per channel
///   pk1_error, pk2_error       feature errors (model - measured) of FL_az (features.h)
///   hf_burst_excess_front/_rear  RMS of the 40-300 Hz band (zero-phase FIR) in the 0.15 s
///                              after the front / rear impact, measured minus model, per channel
///                              (positive: high-frequency energy the model lacks)
///   free_fall_measured_only / free_fall_model_only
///                              seconds of -1 g plateaus on a hub's az in one and not the other
///   unexplained_spectral_line  frequency of a PSD line of the measured channel (1-60 Hz,
///                              1 s Hann segments on [t_f, end]) at least 10x the local median
///                              and within 10 % of no linearised mode of the model
///   run_to_run_std             RMS over time of the across-run standard deviation (aligned runs)
///   front_/rear_impact_timing_std  RMS of the alignment's offsets of the runs (run_alignment.h)
#include "bench/modal_analysis.h"
#include "diagnosis/diagnosis_data.h"

#include <string>
#include <vector>

namespace forkbench {

struct Symptom {
    std::string name;
    std::string channel;
    double value = 0;
    std::string unit;
};

/// @param simulated  the model's channels on data.evalTest or longer
/// @param modes      the model's linearised modes (for the spectral lines; may be empty)
std::vector<Symptom> analyseResiduals(const DiagnosisData& data, const TimeHistory& simulated,
                                      const std::vector<Mode>& modes);

/// The run-to-run scatter per channel (does not depend on a model).
std::vector<Symptom> runScatterSymptoms(const DiagnosisData& data);

}  // namespace forkbench
