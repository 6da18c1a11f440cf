#pragma once
/// RPC III time-history files (MTS Systems; .rsp, .tim, .drv), the exchange format of
/// durability test rigs and fatigue tools (nCode, RPC Pro).
///
/// Layout, as written here and as public readers (the Python packages rpc_reader and
/// rpc3-file, FEDEM's FiRPC3File) read it: a header (rpc3_header.h), then the data in groups. A group holds
/// PTS_PER_GROUP consecutive points of channel 1, then the same points of channel 2, ...;
/// groups follow each other in time. The record is FRAMES x PTS_PER_FRAME points per channel.
///
/// The writer stores FORMAT = BINARY_IEEE_LITTLE_END, FILE_TYPE = TIME_HISTORY,
/// TIME_TYPE = RESPONSE, DATA_TYPE = FLOATING_POINT (float32), PTS_PER_FRAME = PTS_PER_GROUP
/// = 1024, one partition, no half frames, REPEATS = 1, and per channel n: DESC.CHAN_n (the
/// name), UNITS.CHAN_n, SCALE.CHAN_n = 1, LOWER_LIMIT.CHAN_n / UPPER_LIMIT.CHAN_n (the
/// channel's minimum and maximum) and MAP.CHAN_n = n. The format has no field for a record
/// that is not a whole number of frames: the last frame is padded by holding each channel's
/// last value, which adds no turning point. There is no start time either: time restarts at
/// 0 with step DELTA_T.
#include "loads/time_history.h"

#include <cstddef>
#include <string>

namespace forkbench {

constexpr std::size_t kRpc3PointsPerFrame = 1024;
constexpr std::size_t kRpc3MaxChannels = 256;
constexpr std::size_t kRpc3MaxParams = 1024;

/// The bytes of the RPC III file of `history` (every channel, in order).
/// @throws InputError for a history the format cannot hold, naming the channel and value:
/// no channels or fewer than two samples, channels of unequal length, more than 256
/// channels or 1024 header entries, a name or unit longer than 95 characters, a value
/// outside the float32 range.
std::string encodeRpc3TimeHistory(const TimeHistory& history);

/// encodeRpc3TimeHistory, written atomically (write-and-rename).
void writeRpc3File(const std::string& path, const TimeHistory& history);

/// A file as readRpc3Record reads it, with the framing a reader of a record of known length
/// needs to tell the last frame's padding from data.
struct Rpc3Record {
    TimeHistory history;             ///< FRAMES x PTS_PER_FRAME samples per channel, time k x DELTA_T
    double deltaT_s = 0;             ///< DELTA_T
    std::size_t pointsPerFrame = 0;  ///< PTS_PER_FRAME
};

/// Reads a TIME_HISTORY file with FLOATING_POINT (taken as engineering units, as the
/// public readers do) or SHORT_INTEGER data (value = integer x SCALE.CHAN_n), little or big
/// endian, one partition, no half frames. Returns FRAMES x PTS_PER_FRAME samples per
/// channel, the padding of the last frame included; name = DESC.CHAN_n ("CHAN_n" without
/// one), unit = UNITS.CHAN_n ("" without one).
/// @throws InputError naming the file and the keyword or size that is wrong.
Rpc3Record readRpc3Record(const std::string& path);

/// readRpc3Record of the bytes of `file` (named in messages), the in-memory entry point.
Rpc3Record decodeRpc3Record(const std::string& bytes, const std::string& file);

/// readRpc3Record's samples alone.
TimeHistory readRpc3File(const std::string& path);

}  // namespace forkbench
