#include "common/errors.h"
#include "loads/loads_command.h"
#include "loads/rpc3.h"
#include "loads/time_history.h"
#include "tests/support/file_text.h"
#include "tests/scratch_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
    const fs::path p = fs::path(testing_scratch::scratchDir("loads_cmd_" + name));
    fs::remove_all(p);
    return p;
}

std::string firstLine(const fs::path& p) {
    std::ifstream in(p);
    std::string line;
    std::getline(in, line);
    return line;
}

/// A loads.csv-like file: the ASTM E1049 example history as channel A, a sine as B.
std::string writeInput(const fs::path& folder) {
    fs::create_directories(folder);
    TimeHistory h;
    const std::vector<double> astm{-2, 1, -3, 5, -1, 3, -4, 4, -2};
    for (std::size_t k = 0; k < astm.size(); ++k) {
        h.time_s.push_back(0.5 * static_cast<double>(k));
    }
    h.add("mast_Fx", "N").values = astm;
    h.add("hub_FL_Mz", "N m");
    for (std::size_t k = 0; k < astm.size(); ++k)
        h.channels[1].values.push_back(std::cos(M_PI * static_cast<double>(k)));
    const fs::path path = folder / "loads.csv";
    writeTimeHistoryCsv(path.string(), h);
    return path.string();
}

struct CommandRun {
    int exitCode = -1;
    std::string out, err;
};

CommandRun runForkbench(const std::string& arguments, const fs::path& folder) {
    const std::string exe = FORKBENCH_EXECUTABLE;
    EXPECT_TRUE(fs::exists(exe)) << exe << " is missing: build the forkbench target before these tests";
    const fs::path out = folder / "stdout.txt", err = folder / "stderr.txt";
    const std::string command = "'" + exe + "' loads " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    CommandRun r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = testing_files::readFileText(out);
    r.err = testing_files::readFileText(err);
    return r;
}
}  // namespace

TEST(LoadsCommand, WritesTheContractFilesWithTheirHeaders) {
    const fs::path dir = scratch("ok");
    const std::string input = writeInput(dir);
    const fs::path out = dir / "out";
    const CommandRun r = runForkbench("--input '" + input + "' --out '" + out.string() + "' --basquin 100,1e6,3 --rpc", dir);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << "one summary line: " << r.out;
    EXPECT_EQ(firstLine(out / "rainflow.csv"), "channel,range,mean,count");
    EXPECT_EQ(firstLine(out / "del.csv"), "channel,exponent,n_eq,del");
    EXPECT_EQ(firstLine(out / "peaks.csv"), "channel,time_s,value,kind");
    EXPECT_EQ(firstLine(out / "damage.csv"), "channel,damage");
    EXPECT_EQ(firstLine(out / "range_mean.csv"), "channel,unit,range_low,range_high,mean_low,mean_high,count");
    EXPECT_EQ(firstLine(out / "level_crossings.csv"), "channel,unit,level,up_crossings");
    const std::string rainflow = testing_files::readFileText(out / "rainflow.csv");
    // ASTM E1049 example: range 8 counted as two half cycles of different means.
    EXPECT_NE(rainflow.find("mast_Fx,9,0.5,0.5\n"), std::string::npos) << rainflow;
    EXPECT_NE(rainflow.find("mast_Fx,4,1,1\n"), std::string::npos) << rainflow;
    const std::string peaks = testing_files::readFileText(out / "peaks.csv");
    EXPECT_NE(peaks.find("mast_Fx,1.5,5,max\n"), std::string::npos) << peaks;
    EXPECT_NE(peaks.find("mast_Fx,3,-4,min\n"), std::string::npos) << peaks;
    const std::string del = testing_files::readFileText(out / "del.csv");
    EXPECT_NE(del.find("hub_FL_Mz,3,1e+06,"), std::string::npos) << del;
    const TimeHistory rsp = readRpc3File((out / "loads.rsp").string());
    ASSERT_EQ(rsp.channels.size(), 2u);
    EXPECT_EQ(rsp.channels[0].name, "mast_Fx");
    EXPECT_EQ(rsp.channels[1].unit, "N m");
    EXPECT_FALSE(fs::exists(out / "rainflow.csv.tmp"));
}

TEST(LoadsCommand, ChannelSelectionAndDefaults) {
    const fs::path dir = scratch("select");
    LoadsCommandArguments a;
    a.input = writeInput(dir);
    a.out = (dir / "out").string();
    a.channels = "hub_FL_Mz";
    a.channelsGiven = true;
    const std::string summary = runLoadsCommand(a);
    EXPECT_NE(summary.find("1 channel(s)"), std::string::npos) << summary;
    const std::string del = testing_files::readFileText(dir / "out" / "del.csv");
    EXPECT_EQ(del.find("mast_Fx"), std::string::npos);
    // Defaults of the contract: exponents 3, 5, 10 at n_eq 1e6.
    EXPECT_NE(del.find("hub_FL_Mz,3,1e+06,"), std::string::npos) << del;
    EXPECT_NE(del.find("hub_FL_Mz,5,1e+06,"), std::string::npos) << del;
    EXPECT_NE(del.find("hub_FL_Mz,10,1e+06,"), std::string::npos) << del;
    EXPECT_FALSE(fs::exists(dir / "out" / "damage.csv")) << "damage.csv only with --basquin";
    EXPECT_FALSE(fs::exists(dir / "out" / "loads.rsp")) << ".rsp only with --rpc";
}

TEST(LoadsCommand, MeasuredRunInTheDataLayout) {
    const fs::path dir = scratch("measured");
    LoadsCommandArguments a;
    a.input = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-bump-11kmh/runs/run_01.csv";
    a.out = (dir / "out").string();
    a.hysteresis = "2%";
    const std::string summary = runLoadsCommand(a);
    EXPECT_NE(summary.find("12 channel(s) x 10000 samples"), std::string::npos) << summary;
    const std::string levels = testing_files::readFileText(dir / "out" / "level_crossings.csv");
    EXPECT_NE(levels.find("FL_az,m/s^2,"), std::string::npos) << "bare columns are m/s^2 (docs/data-format.md)";
}

TEST(LoadsCommand, BadOptionValuesExitWithCodeTwoAndNameTheValue) {
    const fs::path dir = scratch("bad");
    const std::string input = writeInput(dir);
    const fs::path out = dir / "out";
    const std::string base = "--input '" + input + "' --out '" + out.string() + "' ";
    const std::vector<std::pair<std::string, std::vector<std::string>>> cases{
        {"--n-eq abc", {"--n-eq", "\"abc\""}},
        {"--n-eq -5", {"--n-eq", "\"-5\""}},
        {"--sn-exponents 3,x,10", {"--sn-exponents", "\"x\""}},
        {"--hysteresis -1", {"--hysteresis", "\"-1\""}},
        {"--hysteresis 150%", {"--hysteresis", "\"150%\""}},
        {"--basquin 100,1e6", {"--basquin", "\"100,1e6\""}},
        {"--residue full", {"--residue", "\"full\""}},
        {"--bins 0", {"--bins", "\"0\""}},
        {"--channels mast_Fx,nope", {"nope", "available: mast_Fx, hub_FL_Mz", input}},
    };
    for (const auto& [option, expected] : cases) {
        const CommandRun r = runForkbench(base + option, dir);
        EXPECT_EQ(r.exitCode, 2) << option << ": " << r.err;
        for (const std::string& part : expected) EXPECT_NE(r.err.find(part), std::string::npos) << option << ": " << r.err;
        EXPECT_FALSE(fs::exists(out)) << option << " left output behind";
    }
}

TEST(LoadsCommand, BadInputFileExitsWithCodeTwoNamingIt) {
    const fs::path dir = scratch("badinput");
    fs::create_directories(dir);
    const fs::path input = dir / "broken.csv";
    std::ofstream(input) << "time_s,a [N]\n0,1\n0.5,oops\n";
    const CommandRun r = runForkbench("--input '" + input.string() + "' --out '" + (dir / "out").string() + "'", dir);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find(input.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("oops"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
    const CommandRun missing = runForkbench("--out '" + (dir / "out").string() + "'", dir);
    EXPECT_EQ(missing.exitCode, 2) << "--input is required";
}

TEST(LoadsCommand, ChannelListParsing) {
    EXPECT_EQ(parseChannelList(" a, b ,c"), (std::vector<std::string>{"a", "b", "c"}));
    EXPECT_THROW(parseChannelList("a,,b"), InputError);
    EXPECT_THROW(parseChannelList("a,a"), InputError);
    LoadsCommandArguments a;
    a.hysteresis = "5%";
    EXPECT_TRUE(parseDurabilitySettings(a).hysteresis.relativeToRange);
    EXPECT_DOUBLE_EQ(parseDurabilitySettings(a).hysteresis.value, 0.05);
    a.residue = "repeated";
    EXPECT_EQ(parseDurabilitySettings(a).residue, ResidueMethod::Repeated);
}
