#pragma once
/// Synthetic measured datasets for the hidden-effect tests: the model itself, with one
/// extension switched on (chosen and parameterised by a seed inside physical ranges) or
/// none, plays the truck. So that the diagnosing model cannot fit it exactly, the truth
/// also differs in what the calibration does not fit: body inertias and COM heights by a
/// few per cent, and other integrator settings. Each of the runs varies in speed and in
/// its alignment by up to a sample, carries sensor noise, goes through the rig's low-pass,
/// and the runs are averaged as the rig's software does. The folder has the data layout
/// and says nothing of the truth: its name is a hash, test.json has no hint.
#include "bench/vehicle_spec.h"
#include "common/test_definition.h"

#include <cstdint>
#include <string>

namespace forkbench {

struct SyntheticDatasetOptions {
    std::uint64_t seed = 1;
    /// The hidden extension's id; empty for none. Its parameters are drawn from the seed.
    std::string hiddenExtension;
    int runs = 15;
    double speedScatter = 0.01;        ///< relative standard deviation of each run's speed
    double noise_mps2 = 0.05;          ///< white sensor noise, standard deviation
    double massPropertyScatter = 0.03; ///< relative scatter of inertias and COM heights
    double record_length_s = 0;        ///< 0: the template's
    /// The hidden effect must change the noise-free record by at least this RMS over all
    /// channels (against the same truck without it); parameters are redrawn until it does.
    double minimumVisibility_mps2 = 0.4;
};

struct SyntheticDataset {
    std::string folder;
    ExtensionSetting truth;             ///< what was hidden (for the test's assertion only)
    double visibility_rms_mps2 = 0;     ///< RMS change of the record the hidden effect makes
};

/// Writes the dataset into `parentFolder/<hash>/` and returns it. The template test gives
/// speed, obstacle, sample rate and filter. @throws ComputationError if a run fails.
SyntheticDataset makeSyntheticDataset(const VehicleSpec& base, const TestDefinition& templateTest,
                                      const std::string& parentFolder, const SyntheticDatasetOptions& options);

}  // namespace forkbench
