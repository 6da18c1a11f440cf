#pragma once
/// The data a diagnosis fits and the data it holds out.
///
/// The runs are first aligned on both impacts (run_alignment.h: the rig aligns them on the
/// front impact only, and their speed scatter smears the rear one), then split by their
/// number: the average of the odd runs (1, 3, 5, ...) is what
/// every fit sees; the average of the even runs (2, 4, ...) and each even run on its own are
/// held out: no objective reads them. A model is compared with them by the band-split
/// residual (band_split_residual.h: low band sample by sample, each octave of the high band
/// up to the rig's low-pass by its energy envelope) on one window of the record,
/// [t_f - 0.05 s, end], end = t_r + 0.8 s or the end of the evaluated record, over every
/// acceleration channel of the dataset, in m/s^2 (no per-channel weights).
#include "measurement/band_split_residual.h"
#include "measurement/features.h"
#include "measurement/measured_dataset.h"
#include "measurement/run_alignment.h"
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <string>
#include <vector>

namespace forkbench {

struct DiagnosisData {
    TestDefinition test;        ///< the dataset's test (whole record)
    TestDefinition evalTest;    ///< the record the evaluations simulate (shortened)
    FeatureWindows windows;     ///< of the whole record
    std::vector<std::string> channels;
    std::size_t begin = 0, end = 0;  ///< sample range [begin, end) of the compared window
    TimeHistory average;        ///< all runs (average.csv): symptoms and targets
    TimeHistory fitAverage;     ///< odd runs
    TimeHistory heldoutAverage; ///< even runs
    std::vector<TimeHistory> heldoutRuns;  ///< aligned
    std::vector<TimeHistory> runs;         ///< every run, aligned
    std::vector<RunOffsets> runOffsets;    ///< the alignment's offsets, per run
    BandSplitSettings split;               ///< records cut to evalTest's length
    BandSplit fitBands;                    ///< of the odd runs
    BandSplit heldoutBands;                ///< of the even runs
    std::vector<BandSplit> heldoutRunBands;  ///< of each even run
    int fitRunCount = 0;
    /// The inputs as JSON (vehicle, test, fast, excitation) when read by readDiagnosisInputs:
    /// a worker rank reads the same data from them (remote_candidate_evaluation.h). Empty for
    /// data made in memory, whose evaluations always run in this process.
    std::string source;
};

/// @param evalRecord_s  length of the record evaluations simulate; 0: up to the compared
///   window's end and the filters' margin (DiagnosisSettings::recordEndMargin_s), or the
///   whole record if it is shorter.
/// @param windowEndAfterRear_s  the window closes at t_r + this, or earlier at the end of
///   the evaluated record less 0.05 s (the rig filter's margin).
/// @throws InputError with fewer than two runs (nothing to hold out) or a record too short
/// for the window.
DiagnosisData makeDiagnosisData(const MeasuredDataset& dataset, double wheelbase_m, double evalRecord_s,
                                double windowEndAfterRear_s);

/// A model's record split into bands like the measured runs (cut to evalTest's length).
/// @throws ComputationError if the simulated record is shorter than the window.
BandSplit modelBands(const DiagnosisData& data, const TimeHistory& simulated);

/// The band-split residual per channel as RMS (m/s^2, data.channels order) and its mean
/// square over the channels ((m/s^2)^2): what every fit minimises and the hold-out measures.
std::vector<double> bandResidualChannelRms(const DiagnosisData& data, const BandSplit& model, const BandSplit& measured);
double bandResidualMeanSquare(const DiagnosisData& data, const BandSplit& model, const BandSplit& measured);

/// The plain time-domain residual per channel (the symptoms' residual_rms): RMS over the
/// window's samples of (s - m), m/s^2, in data.channels order.
/// @throws ComputationError if the simulated record is shorter than the window.
std::vector<double> channelRmsResidual(const DiagnosisData& data, const TimeHistory& simulated,
                                       const TimeHistory& measured);

/// The effective number of independent samples of a residual on the window: per channel,
/// the sample count divided by its integral correlation length (1 + 2 sum of the
/// autocorrelation up to its first zero crossing), summed over channels. The criterion's N.
double effectiveSampleCount(const DiagnosisData& data, const TimeHistory& simulated, const TimeHistory& measured);

}  // namespace forkbench
