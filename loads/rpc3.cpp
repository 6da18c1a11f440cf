#include "loads/rpc3.h"

#include "common/errors.h"
#include "common/file_output.h"
#include "common/number_format.h"
#include "loads/rpc3_header.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>

namespace forkbench {

namespace {

void appendFloat32LittleEndian(std::string& out, float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    for (int b = 0; b < 4; ++b) out += static_cast<char>((bits >> (8 * b)) & 0xffu);
}

std::uint32_t readUnsigned(const unsigned char* p, std::size_t bytes, bool bigEndian) {
    std::uint32_t v = 0;
    for (std::size_t b = 0; b < bytes; ++b) {
        const std::size_t shift = 8 * (bigEndian ? bytes - 1 - b : b);
        v |= static_cast<std::uint32_t>(p[b]) << shift;
    }
    return v;
}

std::string formatFloat32(double value) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(value));
    return std::string(buf, r.ptr);
}

std::string channelKey(const char* stem, std::size_t channel) {
    return std::string(stem) + ".CHAN_" + std::to_string(channel + 1);
}

void validate(const TimeHistory& h) {
    if (h.channels.empty()) throw InputError("RPC III export: no channels to write");
    if (h.channels.size() > kRpc3MaxChannels)
        throw InputError("RPC III export: " + std::to_string(h.channels.size()) + " channels, the format holds at most " +
                         std::to_string(kRpc3MaxChannels) + " (choose fewer with --channels)");
    if (h.sampleCount() < 2 || !(h.sampleStep() > 0))
        throw InputError("RPC III export: needs at least two samples on an increasing time base, got " +
                         std::to_string(h.sampleCount()));
    const double maxFloat = std::numeric_limits<float>::max();
    for (const Channel& c : h.channels) {
        if (c.values.size() != h.sampleCount())
            throw InputError("RPC III export: channel \"" + c.name + "\" has " + std::to_string(c.values.size()) +
                             " samples, the time base " + std::to_string(h.sampleCount()));
        for (std::size_t k = 0; k < c.values.size(); ++k)
            if (!(std::abs(c.values[k]) <= maxFloat))
                throw InputError("RPC III export: channel \"" + c.name + "\" sample " + std::to_string(k) + " (" +
                                 formatNumber(c.values[k]) + ") does not fit a float32");
    }
}

}  // namespace

std::string encodeRpc3TimeHistory(const TimeHistory& history) {
    validate(history);
    const std::size_t channels = history.channels.size();
    const std::size_t samples = history.sampleCount();
    const std::size_t frames = (samples + kRpc3PointsPerFrame - 1) / kRpc3PointsPerFrame;
    const std::size_t perChannel = 6;
    const std::size_t params = 19 + perChannel * channels;
    if (params > kRpc3MaxParams)
        throw InputError("RPC III export: " + std::to_string(channels) + " channels need " + std::to_string(params) +
                         " header entries, the format holds at most " + std::to_string(kRpc3MaxParams) +
                         " (choose fewer with --channels)");

    Rpc3Header header;
    header.set("FORMAT", "BINARY_IEEE_LITTLE_END");
    header.set("NUM_HEADER_BLOCKS", std::to_string((params + 3) / 4));
    header.set("NUM_PARAMS", std::to_string(params));
    header.set("FILE_TYPE", "TIME_HISTORY");
    header.set("TIME_TYPE", "RESPONSE");
    header.set("DELTA_T", formatNumber(history.sampleStep()));
    header.set("CHANNELS", std::to_string(channels));
    header.set("PTS_PER_FRAME", std::to_string(kRpc3PointsPerFrame));
    header.set("PTS_PER_GROUP", std::to_string(kRpc3PointsPerFrame));
    header.set("FRAMES", std::to_string(frames));
    header.set("DATA_TYPE", "FLOATING_POINT");
    header.set("HALF_FRAMES", "0");
    header.set("REPEATS", "1");
    header.set("BYPASS_FILTER", "0");
    header.set("PARTITIONS", "1");
    header.set("PART.CHAN_1", "1");
    header.set("PART.NCHAN_1", std::to_string(channels));
    header.set("INT_FULL_SCALE", "32768");
    header.set("OPERATION", "forkbench loads");
    for (std::size_t c = 0; c < channels; ++c) {
        const Channel& ch = history.channels[c];
        double lowest = ch.values[0], highest = ch.values[0];
        for (double v : ch.values) {
            lowest = std::min(lowest, v);
            highest = std::max(highest, v);
        }
        header.set(channelKey("DESC", c), ch.name);
        header.set(channelKey("UNITS", c), ch.unit);
        header.set(channelKey("SCALE", c), "1");
        header.set(channelKey("LOWER_LIMIT", c), formatFloat32(lowest));
        header.set(channelKey("UPPER_LIMIT", c), formatFloat32(highest));
        header.set(channelKey("MAP", c), std::to_string(c + 1));
    }
    std::string out = header.encode();
    out.reserve(out.size() + frames * kRpc3PointsPerFrame * channels * 4);
    for (std::size_t f = 0; f < frames; ++f) {
        for (const Channel& ch : history.channels) {
            for (std::size_t p = 0; p < kRpc3PointsPerFrame; ++p) {
                const std::size_t k = std::min(f * kRpc3PointsPerFrame + p, samples - 1);
                appendFloat32LittleEndian(out, static_cast<float>(ch.values[k]));
            }
        }
    }
    return out;
}

void writeRpc3File(const std::string& path, const TimeHistory& history) {
    writeFileAtomically(path, encodeRpc3TimeHistory(history));
}

TimeHistory readRpc3File(const std::string& path) {
    return readRpc3Record(path).history;
}

Rpc3Record readRpc3Record(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open file");
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return decodeRpc3Record(bytes, path);
}

Rpc3Record decodeRpc3Record(const std::string& bytes, const std::string& path) {
    const Rpc3Header h = Rpc3Header::decode(bytes, path);

    const std::string& format = h.get("FORMAT", path);
    bool bigEndian = false;
    if (format == "BINARY_IEEE_BIG_END") bigEndian = true;
    else if (format != "BINARY_IEEE_LITTLE_END" && format != "BINARY")
        throw InputError(path + ": RPC III FORMAT \"" + format + "\" is not supported (binary IEEE little or big end)");
    if (h.get("FILE_TYPE", path) != "TIME_HISTORY")
        throw InputError(path + ": RPC III FILE_TYPE \"" + h.get("FILE_TYPE", path) + "\" is not TIME_HISTORY");
    const std::string dataType = h.has("DATA_TYPE") ? h.get("DATA_TYPE", path) : "SHORT_INTEGER";
    if (dataType != "FLOATING_POINT" && dataType != "SHORT_INTEGER")
        throw InputError(path + ": RPC III DATA_TYPE \"" + dataType + "\" is not supported (FLOATING_POINT, SHORT_INTEGER)");
    const bool isFloat = dataType == "FLOATING_POINT";
    const std::size_t valueBytes = isFloat ? 4 : 2;

    const long channels = h.getInteger("CHANNELS", path);
    const long pointsPerFrame = h.getInteger("PTS_PER_FRAME", path);
    const long pointsPerGroup = h.getInteger("PTS_PER_GROUP", path);
    const long frames = h.getInteger("FRAMES", path);
    const double step = h.getNumber("DELTA_T", path);
    auto bad = [&path](const std::string& what) { return InputError(path + ": RPC III " + what); };
    if (channels < 1 || channels > static_cast<long>(kRpc3MaxChannels))
        throw bad("CHANNELS = " + std::to_string(channels) + " is outside 1.." + std::to_string(kRpc3MaxChannels));
    if (pointsPerFrame < 1 || frames < 1) throw bad("PTS_PER_FRAME and FRAMES must be positive");
    if (pointsPerGroup < pointsPerFrame || pointsPerGroup % pointsPerFrame != 0)
        throw bad("PTS_PER_GROUP = " + std::to_string(pointsPerGroup) + " is not a multiple of PTS_PER_FRAME = " +
                  std::to_string(pointsPerFrame));
    if (!(step > 0)) throw bad("DELTA_T = " + h.get("DELTA_T", path) + " is not positive");
    if (h.getInteger("HALF_FRAMES", 0, path) != 0) throw bad("HALF_FRAMES other than 0 are not supported");
    if (h.getInteger("PARTITIONS", 1, path) != 1) throw bad("files with several PARTITIONS are not supported");

    // Every point of every channel takes valueBytes of the file: a header claiming more points
    // than the file can hold is refused before FRAMES x PTS_PER_FRAME is formed, which could
    // overflow and wrap to a size that passes the size check below. (A group may be larger
    // than the data of a short single-channel record, never larger than the file itself.)
    const std::size_t maxPoints = bytes.size() / valueBytes / static_cast<std::size_t>(channels);
    if (static_cast<std::size_t>(pointsPerGroup) > bytes.size() ||
        static_cast<std::size_t>(frames) > maxPoints / static_cast<std::size_t>(pointsPerFrame))
        throw bad("data truncated: FRAMES = " + std::to_string(frames) + " x PTS_PER_FRAME = " +
                  std::to_string(pointsPerFrame) + " (PTS_PER_GROUP = " + std::to_string(pointsPerGroup) +
                  ") points per channel do not fit the " + std::to_string(bytes.size()) + "-byte file");

    const std::size_t nChannels = static_cast<std::size_t>(channels);
    const std::size_t group = static_cast<std::size_t>(pointsPerGroup);
    const std::size_t samples = static_cast<std::size_t>(frames) * static_cast<std::size_t>(pointsPerFrame);
    const std::size_t dataStart =
        static_cast<std::size_t>(h.getInteger("NUM_HEADER_BLOCKS", path)) * Rpc3Header::kBlockBytes;
    const std::size_t lastGroup = (samples - 1) / group;
    const std::size_t needed =
        dataStart + ((lastGroup * nChannels + nChannels - 1) * group + (samples - 1) % group + 1) * valueBytes;
    if (bytes.size() < needed)
        throw bad("data truncated: " + std::to_string(bytes.size()) + " bytes, the header describes " +
                  std::to_string(needed));

    Rpc3Record record;
    record.deltaT_s = step;
    record.pointsPerFrame = static_cast<std::size_t>(pointsPerFrame);
    TimeHistory& history = record.history;
    history.time_s.resize(samples);
    for (std::size_t k = 0; k < samples; ++k) history.time_s[k] = static_cast<double>(k) * step;
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data()) + dataStart;
    for (std::size_t c = 0; c < nChannels; ++c) {
        const std::string desc = channelKey("DESC", c), units = channelKey("UNITS", c);
        Channel& ch = history.add(h.has(desc) ? h.get(desc, path) : "CHAN_" + std::to_string(c + 1),
                                  h.has(units) ? h.get(units, path) : "");
        const double scale = isFloat ? 1.0 : h.getNumber(channelKey("SCALE", c), path);
        ch.values.resize(samples);
        for (std::size_t k = 0; k < samples; ++k) {
            const std::size_t at = ((k / group * nChannels + c) * group + k % group) * valueBytes;
            const std::uint32_t raw = readUnsigned(data + at, valueBytes, bigEndian);
            if (isFloat) {
                float f = 0;
                std::memcpy(&f, &raw, sizeof f);
                if (!std::isfinite(f))
                    throw bad("channel " + std::to_string(c + 1) + " (\"" + ch.name + "\") sample " +
                              std::to_string(k) + " is not finite");
                ch.values[k] = f;
            } else {
                ch.values[k] = static_cast<std::int16_t>(static_cast<std::uint16_t>(raw)) * scale;
            }
        }
    }
    return record;
}

}  // namespace forkbench
