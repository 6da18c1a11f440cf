#include "common/errors.h"
#include "reports/sha256.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace forkbench;

// FIPS 180-2, appendix B: the one-block and two-block examples; and the empty message.
TEST(Sha256, MatchesTheFipsExamples) {
    EXPECT_EQ(calcSha256(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    EXPECT_EQ(calcSha256("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(calcSha256("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
              "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, FileHashEqualsTheHashOfItsBytesAcrossReadChunks) {
    const auto path = std::filesystem::path(testing_scratch::scratchDir("sha256_test.bin"));
    std::string bytes;
    for (int k = 0; k < 200000; ++k) bytes.push_back(static_cast<char>((k * 7919) % 251));  // > one 64 KiB chunk
    std::ofstream(path, std::ios::binary) << bytes;
    EXPECT_EQ(calcFileSha256(path.string()), calcSha256(bytes));
    std::filesystem::remove(path);
}

TEST(Sha256, MissingFileIsAnInputErrorNamingIt) {
    try {
        calcFileSha256("/nonexistent/forkbench/vehicle.json");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/forkbench/vehicle.json"), std::string::npos) << e.what();
    }
}
