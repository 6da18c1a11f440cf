// `loads` into an existing --out: the earlier run's results go first, and a folder another
// command holds is refused (common/output_folder.h).
#include "common/output_folder.h"
#include "loads/loads_command.h"
#include "tests/support/file_text.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {
fs::path freshFolder(const std::string& tag) { return testing_scratch::freshScratchDir(tag, true); }

std::string writeInput(const fs::path& dir) {
    const fs::path input = dir / "loads.csv";
    std::ofstream(input) << "time_s,mast_Fx [N]\n0,0\n0.5,5\n1,-4\n1.5,3\n2,-1\n";
    return input.string();
}

}  // namespace

TEST(LoadsOutputFolder, ARerunRemovesTheEarlierRunsOptionalResults) {
    const fs::path dir = freshFolder("loads_rerun");
    LoadsCommandArguments a;
    a.input = writeInput(dir);
    a.out = (dir / "out").string();
    a.basquin = "100,1e6,3";
    a.basquinGiven = true;
    a.rpc = true;
    runLoadsCommand(a);
    ASSERT_TRUE(fs::exists(dir / "out" / "damage.csv"));
    ASSERT_TRUE(fs::exists(dir / "out" / "loads.rsp"));
    std::ofstream(dir / "out" / "other-input.rsp") << "an .rsp of an earlier --input\n";
    std::ofstream(dir / "out" / "notes.txt") << "not a result\n";

    LoadsCommandArguments plain;
    plain.input = a.input;
    plain.out = a.out;
    runLoadsCommand(plain);
    EXPECT_FALSE(fs::exists(dir / "out" / "damage.csv")) << "no --basquin this time";
    EXPECT_FALSE(fs::exists(dir / "out" / "loads.rsp")) << "no --rpc this time";
    EXPECT_FALSE(fs::exists(dir / "out" / "other-input.rsp"));
    EXPECT_TRUE(fs::exists(dir / "out" / "rainflow.csv"));
    EXPECT_TRUE(fs::exists(dir / "out" / "notes.txt")) << "files that are not results stay";
}

TEST(LoadsOutputFolder, AFolderInUseIsRefusedWithExitCodeTwo) {
    const fs::path dir = freshFolder("loads_locked");
    const std::string input = writeInput(dir);
    const fs::path out = dir / "out";
    const std::string command = "'" + std::string(FORKBENCH_EXECUTABLE) + "' loads --input '" + input + "' --out '" +
                                out.string() + "' >'" + (dir / "stdout.txt").string() + "' 2>'" +
                                (dir / "stderr.txt").string() + "'";
    {
        const OutputFolderLock holder(out.string(), "calibrate");
        const int status = std::system(command.c_str());
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 2);
        const std::string err = testing_files::readFileText(dir / "stderr.txt");
        EXPECT_NE(err.find("forkbench: error: --out " + out.string() + ": the folder is in use by pid"),
                  std::string::npos) << err;
        EXPECT_NE(err.find("forkbench calibrate"), std::string::npos) << err;
        EXPECT_FALSE(fs::exists(out / "rainflow.csv")) << "nothing written into a folder in use";
    }
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << testing_files::readFileText(dir / "stderr.txt");
    EXPECT_TRUE(fs::exists(out / "rainflow.csv"));
}
