#include "common/errors.h"
#include "loads/rpc3.h"
#include "loads/rpc3_header.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace forkbench;

namespace {
std::string tempPath(const std::string& name) {
    return testing_scratch::scratchDir("rpc_" + name);
}

void writeBytes(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
}

TimeHistory sampleHistory(std::size_t n) {
    TimeHistory h;
    for (std::size_t k = 0; k < n; ++k) h.time_s.push_back(static_cast<double>(k) * 0.0005);
    h.add("hub_FL_Fz", "N");
    h.add("hub_FL_Mz", "N m");
    Channel& a = h.channels[0];
    Channel& b = h.channels[1];
    for (std::size_t k = 0; k < n; ++k) {
        a.values.push_back(1.2e4 * std::sin(0.01 * static_cast<double>(k)) + 3.3e4);
        b.values.push_back(-250.0 + 0.125 * static_cast<double>(k % 97));
    }
    return h;
}

/// Text of a header field at a byte offset, up to its NUL.
std::string fieldAt(const std::string& bytes, std::size_t offset) { return std::string(bytes.c_str() + offset); }

float floatAt(const std::string& bytes, std::size_t offset) {
    const auto* p = reinterpret_cast<const unsigned char*>(bytes.data()) + offset;
    const std::uint32_t bits = p[0] | (p[1] << 8) | (p[2] << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
    float f = 0;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

std::size_t entryOffset(const std::string& bytes, const std::string& keyword) {
    for (std::size_t at = 0; at + 128 <= bytes.size(); at += 128)
        if (fieldAt(bytes, at) == keyword) return at;
    ADD_FAILURE() << "no header entry " << keyword;
    return 0;
}
}  // namespace

TEST(Rpc3, HeaderAndDataFollowThePublishedLayout) {
    const TimeHistory h = sampleHistory(2500);
    const std::string bytes = encodeRpc3TimeHistory(h);
    // 128-byte entries: 32-byte keyword, 96-byte value; the three fixed ones first.
    EXPECT_EQ(fieldAt(bytes, 0), "FORMAT");
    EXPECT_EQ(fieldAt(bytes, 32), "BINARY_IEEE_LITTLE_END");
    EXPECT_EQ(fieldAt(bytes, 128), "NUM_HEADER_BLOCKS");
    EXPECT_EQ(fieldAt(bytes, 256), "NUM_PARAMS");
    const std::size_t blocks = std::stoul(fieldAt(bytes, 128 + 32));
    const std::size_t params = std::stoul(fieldAt(bytes, 256 + 32));
    EXPECT_EQ(blocks, (params + 3) / 4);
    EXPECT_EQ(fieldAt(bytes, entryOffset(bytes, "DATA_TYPE") + 32), "FLOATING_POINT");
    EXPECT_EQ(fieldAt(bytes, entryOffset(bytes, "FILE_TYPE") + 32), "TIME_HISTORY");
    EXPECT_EQ(std::stod(fieldAt(bytes, entryOffset(bytes, "DELTA_T") + 32)), 0.0005);
    EXPECT_EQ(fieldAt(bytes, entryOffset(bytes, "CHANNELS") + 32), "2");
    EXPECT_EQ(fieldAt(bytes, entryOffset(bytes, "FRAMES") + 32), "3");
    EXPECT_EQ(fieldAt(bytes, entryOffset(bytes, "DESC.CHAN_2") + 32), "hub_FL_Mz");
    EXPECT_EQ(fieldAt(bytes, entryOffset(bytes, "UNITS.CHAN_2") + 32), "N m");
    // Data: groups of 1024 float32 per channel, channel after channel, group after group.
    const std::size_t data = blocks * 512;
    EXPECT_EQ(bytes.size(), data + 3 * 2 * 1024 * 4);
    EXPECT_EQ(floatAt(bytes, data), static_cast<float>(h.channels[0].values[0]));
    EXPECT_EQ(floatAt(bytes, data + 1024 * 4), static_cast<float>(h.channels[1].values[0]));
    EXPECT_EQ(floatAt(bytes, data + 2 * 1024 * 4 + 5 * 4), static_cast<float>(h.channels[0].values[1029]));
    // Padding of the last frame holds the last value.
    EXPECT_EQ(floatAt(bytes, bytes.size() - 4), static_cast<float>(h.channels[1].values.back()));
}

TEST(Rpc3, RoundTripKeepsNamesUnitsStepAndFloat32Values) {
    const TimeHistory h = sampleHistory(2500);
    const std::string path = tempPath("roundtrip.rsp");
    writeRpc3File(path, h);
    const TimeHistory r = readRpc3File(path);
    ASSERT_EQ(r.channels.size(), 2u);
    ASSERT_EQ(r.sampleCount(), 3u * 1024u);
    EXPECT_DOUBLE_EQ(r.sampleStep(), 0.0005);
    for (std::size_t c = 0; c < 2; ++c) {
        EXPECT_EQ(r.channels[c].name, h.channels[c].name);
        EXPECT_EQ(r.channels[c].unit, h.channels[c].unit);
        for (std::size_t k = 0; k < h.sampleCount(); ++k)
            ASSERT_EQ(r.channels[c].values[k], static_cast<double>(static_cast<float>(h.channels[c].values[k])))
                << "channel " << c << " sample " << k;
        for (std::size_t k = h.sampleCount(); k < r.sampleCount(); ++k)
            ASSERT_EQ(r.channels[c].values[k], static_cast<double>(static_cast<float>(h.channels[c].values.back())));
    }
}

TEST(Rpc3, ReadsShortIntegerGroupsOfSeveralFrames) {
    // Hand-built file independent of the writer: 2 channels, 4 points per frame, 2 frames
    // per group, 3 frames (the second group half used), SHORT_INTEGER scaled by 0.5 and 2.
    Rpc3Header header;
    const std::vector<std::pair<std::string, std::string>> entries{
        {"FORMAT", "BINARY_IEEE_LITTLE_END"}, {"NUM_HEADER_BLOCKS", "3"}, {"NUM_PARAMS", "12"},
        {"FILE_TYPE", "TIME_HISTORY"}, {"DELTA_T", "0.01"}, {"CHANNELS", "2"}, {"PTS_PER_FRAME", "4"},
        {"PTS_PER_GROUP", "8"}, {"FRAMES", "3"}, {"DATA_TYPE", "SHORT_INTEGER"}, {"SCALE.CHAN_1", "0.5"},
        {"SCALE.CHAN_2", "2"}};
    for (const auto& [k, v] : entries) header.set(k, v);
    std::string bytes = header.encode();
    ASSERT_EQ(bytes.size(), 3u * 512u);
    auto put = [&bytes](int v) {
        bytes += static_cast<char>(v & 0xff);
        bytes += static_cast<char>((v >> 8) & 0xff);
    };
    for (int g = 0; g < 2; ++g)
        for (int c = 0; c < 2; ++c)
            for (int p = 0; p < 8; ++p) put((c == 0 ? 1 : -1) * (g * 8 + p));
    const std::string path = tempPath("short.rsp");
    writeBytes(path, bytes);
    const TimeHistory r = readRpc3File(path);
    ASSERT_EQ(r.sampleCount(), 12u);
    for (std::size_t k = 0; k < 12; ++k) {
        EXPECT_DOUBLE_EQ(r.channels[0].values[k], 0.5 * static_cast<double>(k));
        EXPECT_DOUBLE_EQ(r.channels[1].values[k], -2.0 * static_cast<double>(k));
    }
    EXPECT_EQ(r.channels[0].name, "CHAN_1");
    EXPECT_DOUBLE_EQ(r.time_s[11], 0.11);
}

TEST(Rpc3, ReaderRejectsForeignAndTruncatedFiles) {
    const std::string foreign = tempPath("foreign.rsp");
    writeBytes(foreign, std::string(1024, 'x'));
    try {
        readRpc3File(foreign);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not an RPC III file"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(foreign), std::string::npos) << e.what();
    }
    std::string bytes = encodeRpc3TimeHistory(sampleHistory(100));
    bytes.resize(bytes.size() - 10);
    const std::string cut = tempPath("cut.rsp");
    writeBytes(cut, bytes);
    try {
        readRpc3File(cut);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    }
}

TEST(Rpc3, WriterRejectsWhatTheFormatCannotHold) {
    TimeHistory h = sampleHistory(10);
    h.channels[0].name = std::string(100, 'n');
    EXPECT_THROW(encodeRpc3TimeHistory(h), InputError);
    h = sampleHistory(10);
    h.channels[1].values[3] = 1e39;
    try {
        encodeRpc3TimeHistory(h);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("hub_FL_Mz"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("float32"), std::string::npos) << e.what();
    }
    EXPECT_THROW(encodeRpc3TimeHistory(TimeHistory{}), InputError);
}

TEST(Rpc3, HeaderSizesThatWouldOverflowAreRefusedAsInputErrors) {
    // Products of header numbers wrap around in 64 bits: 2^55 + 1 blocks of 512 bytes is 512
    // bytes, and 2^33 frames of 2^31 points is 0 points. Each must be an input error naming
    // the keyword, not an out-of-range read or an empty record.
    auto decodeError = [](const std::vector<std::pair<std::string, std::string>>& entries) {
        Rpc3Header header;
        for (const auto& [k, v] : entries) header.set(k, v);
        const std::string bytes = header.encode() + std::string(4096, '\0');
        try {
            decodeRpc3Record(bytes, "crafted.rsp");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    const std::string blocks = decodeError({{"FORMAT", "BINARY_IEEE_LITTLE_END"},
                                            {"NUM_HEADER_BLOCKS", "36028797018963969"},
                                            {"NUM_PARAMS", "3"}});
    EXPECT_NE(blocks.find("crafted.rsp: RPC III NUM_HEADER_BLOCKS = 36028797018963969 does not fit"),
              std::string::npos) << blocks;
    const std::string frames = decodeError({{"FORMAT", "BINARY_IEEE_LITTLE_END"}, {"NUM_HEADER_BLOCKS", "3"},
                                            {"NUM_PARAMS", "11"}, {"FILE_TYPE", "TIME_HISTORY"},
                                            {"DELTA_T", "0.01"}, {"CHANNELS", "1"},
                                            {"PTS_PER_FRAME", "2147483648"}, {"PTS_PER_GROUP", "2147483648"},
                                            {"FRAMES", "8589934592"}, {"DATA_TYPE", "FLOATING_POINT"},
                                            {"HALF_FRAMES", "0"}});
    EXPECT_NE(frames.find("crafted.rsp: RPC III data truncated: FRAMES = 8589934592 x PTS_PER_FRAME = 2147483648"),
              std::string::npos) << frames;
}
