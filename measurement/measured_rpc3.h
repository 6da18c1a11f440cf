#pragma once
/// A measured run recorded as an RPC III time history (`runs/run_NN.rsp`, loads/rpc3.h), the
/// file a durability rig writes, read onto the dataset's own time base (docs/data-format.md,
/// section 1.4).
///
/// The file must already be at the dataset's rate: DELTA_T is checked against
/// 1 / sample_rate_hz and a different rate is refused, never resampled (resampling would
/// change the signal the features and the diagnosis compare). RPC III stores whole frames, so
/// a record that is not a whole number of frames comes with its last frame padded; the
/// record length is test.json's, and the samples after round(record_length_s x
/// sample_rate_hz) are dropped. Padding longer than one frame means a record of another
/// length and is an error.
#include "common/test_definition.h"
#include "loads/time_history.h"

#include <string>

namespace forkbench {

/// True for a file the dataset reader reads as RPC III (extension `.rsp`).
bool isRpc3RunFile(const std::string& path);

/// The samples of an RPC III run on the time base k / sample_rate_hz, exactly
/// test.sampleCount() of them, every channel's UNITS.CHAN_n checked to be m/s^2 (test.json's
/// `units`). Channel names are left to the dataset reader, which checks them as it checks a
/// CSV header. @throws InputError naming the file, the header keyword and channel, the value
/// and what was expected.
TimeHistory readMeasuredRpc3Samples(const std::string& path, const TestDefinition& test);

}  // namespace forkbench
