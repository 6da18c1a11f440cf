// `forkbench campaign` end to end on short records: one folder and one table row per case,
// a failed case as a row (exit 1), the same table with one job or two and after a resume,
// a bad plan refused before anything is written (exit 2), and the speed override's physics:
// the rear axle meets the obstacle a wheelbase after the front at the case's speed.
#include "common/file_output.h"
#include "common/json_input.h"
#include "tests/support/file_text.h"
#include "tests/scratch_dir.h"
#include "tests/support/model_dataset.h"
#include "tests/support/process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <functional>
#include <thread>
#include <fstream>
#include <sstream>

using namespace forkbench;
namespace fs = std::filesystem;

namespace {

struct CampaignCommand : testing::Test {
    fs::path dir = testing_scratch::freshScratchDir("campaign_command", true);
    void TearDown() override {
        if (!HasFailure()) fs::remove_all(dir);
    }
    /// The bundled test.json with a 2.6 s record (both impacts and the pk windows).
    std::string shortTest() {
        const fs::path test = dir / "test";
        fs::create_directories(test);
        nlohmann::json t = readJsonFile(synthetic::kBundledDataset + "/test.json");
        t["record_length_s"] = 2.6;
        t.erase("runs");
        writeJsonFile((test / "test.json").string(), t);
        return test.string();
    }
    std::string plan(const std::string& cases) {
        const std::string file = (dir / "plan.json").string();
        writeFileAtomically(file, "{\"cases\": [" + cases + "]}");
        return file;
    }
    std::string aCase(const std::string& name, const std::string& fields, const std::string& test) {
        return R"({"name": ")" + name + R"(", "vehicle": ")" + synthetic::kBundledVehicle + R"(", "test": ")" + test +
               "\"" + fields + "}";
    }
    testing_process::Result run(const std::vector<std::string>& args, const std::string& name) {
        return testing_process::runForkbench(args, (dir / name).string());
    }
    /// The kill tests' plan: cases v9..v12 at 9..12 km/h (slower would end the pk2 window
    /// after the 2.6 s record).
    std::string fourSpeedsPlan() {
        const std::string test = shortTest();
        std::string cases;
        for (int kmh : {9, 10, 11, 12})
            cases += (cases.empty() ? "" : ",") +
                     aCase("v" + std::to_string(kmh), R"(, "overrides": {"speed_kmh": )" + std::to_string(kmh) + "}", test);
        return plan(cases);
    }
    /// The cases v9..v12 of the kill tests with their result.json in `out`.
    static int finishedCases(const fs::path& out) {
        int n = 0;
        for (const char* c : {"v9", "v10", "v11", "v12"}) n += fs::exists(out / "cases" / c / "result.json");
        return n;
    }
    /// Waits (at most two minutes) until `count` of them have finished.
    static void waitForFinishedCases(const fs::path& out, int count) {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
        while (finishedCases(out) < count && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
};

}  // namespace

TEST_F(CampaignCommand, CasesRunIntoFoldersAndOneTableWhateverTheJobsAndAResume) {
    const std::string test = shortTest();
    const std::string p = plan(aCase("slow", R"(, "overrides": {"speed_kmh": 8})", test) + "," + aCase("nominal", "", test) + "," +
                               aCase("sinks", R"(, "overrides": {"contact.front.ground.stiffness": 1000})", test));
    const auto one = run({"campaign", "--plan", p, "--out", (dir / "one").string(), "--jobs", "1"}, "one");
    EXPECT_EQ(one.code, 1) << one.err;  // a case failed; the table is complete
    const auto two = run({"campaign", "--plan", p, "--out", (dir / "two").string(), "--jobs", "2"}, "two");
    EXPECT_EQ(two.code, 1) << two.err;
    const std::string table = testing_files::readFileText(dir / "one" / "campaign.csv");
    EXPECT_EQ(table, testing_files::readFileText(dir / "two" / "campaign.csv"));

    std::istringstream lines(table);
    std::string header, slow, nominal, sinks;
    std::getline(lines, header);
    std::getline(lines, slow);
    std::getline(lines, nominal);
    std::getline(lines, sinks);
    EXPECT_EQ(header.rfind("case,status,speed_kmh,contact.front.ground.stiffness,pk1_mps2,", 0), 0u) << header;
    EXPECT_EQ(slow.rfind("slow,ok,8,,", 0), 0u) << slow;
    EXPECT_EQ(nominal.rfind("nominal,ok,11,,", 0), 0u) << nominal;  // a test field shows the file's value
    EXPECT_EQ(sinks.rfind("sinks,failed,11,1000,,", 0), 0u) << sinks;
    EXPECT_NE(sinks.find("did not touch the obstacle"), std::string::npos) << sinks;
    for (const char* c : {"slow", "nominal", "sinks"}) {
        EXPECT_TRUE(fs::exists(dir / "one" / "cases" / c / "case.json")) << c;
        EXPECT_TRUE(fs::exists(dir / "one" / "cases" / c / "result.json")) << c;
    }
    EXPECT_TRUE(fs::exists(dir / "one" / "cases" / "slow" / "channels.csv"));

    // The speed override: the front impact stays where the record puts it, and the rear
    // axle meets the obstacle a wheelbase later at 8 km/h (not 11).
    const nlohmann::json s = readJsonFile((dir / "one" / "cases" / "slow" / "summary.json").string());
    const double wheelbase = readVehicleSpec(synthetic::kBundledVehicle).wheelbase_m();
    EXPECT_NEAR(s["features"]["front_impact_s"].get<double>(), 0.75, 0.002);
    EXPECT_NEAR(s["features"]["rear_impact_s"].get<double>() - s["features"]["front_impact_s"].get<double>(),
                wheelbase / (8.0 / 3.6), 0.01);

    // Resume: a case without its result.json is simulated again, the others are kept.
    fs::remove(dir / "one" / "cases" / "nominal" / "result.json");
    const auto resumed = run({"campaign", "--plan", p, "--out", (dir / "one").string(), "--resume"}, "resumed");
    EXPECT_EQ(resumed.code, 1) << resumed.err;
    EXPECT_NE(resumed.err.find("2 finished earlier, 1 to simulate"), std::string::npos) << resumed.err;
    EXPECT_EQ(testing_files::readFileText(dir / "one" / "campaign.csv"), table);
}

TEST_F(CampaignCommand, ABadOverrideIsABadPlanAndWritesNothing) {
    const std::string test = shortTest();
    const std::string p = plan(aCase("ok", "", test) + "," + aCase("bad", R"(, "overrides": {"hub.front.Ktz": -5})", test));
    const auto r = run({"campaign", "--plan", p, "--out", (dir / "out").string()}, "bad");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("plan.json: cases[1].overrides.hub.front.Ktz: -5 must not be negative"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CampaignCommand, AKilledCampaignResumesToTheSameTableWithEveryCaseOnce) {
    const std::string p = fourSpeedsPlan();
    const auto straight = run({"campaign", "--plan", p, "--out", (dir / "straight").string()}, "straight");
    ASSERT_EQ(straight.code, 0) << straight.err;

    // Killed (SIGKILL: no clean-up of any kind) once two cases have finished.
    const fs::path killed = dir / "killed";
    const pid_t pid = testing_process::spawnForkbench({"campaign", "--plan", p, "--out", killed.string()},
                                                      (dir / "killed.out").string(), (dir / "killed.err").string());
    CampaignCommand::waitForFinishedCases(killed, 2);
    kill(pid, SIGKILL);
    EXPECT_EQ(testing_process::waitExitCode(pid), 128 + SIGKILL);
    const int before = CampaignCommand::finishedCases(killed);
    ASSERT_GE(before, 2) << testing_files::readFileText(dir / "killed.err");
    ASSERT_LT(before, 4) << "the campaign finished before it was killed: nothing was resumed";
    EXPECT_FALSE(fs::exists(killed / "campaign.csv"));  // the table is written at the end only

    const auto resumed = run({"campaign", "--plan", p, "--out", killed.string(), "--resume"}, "resumed");
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_NE(resumed.err.find(std::to_string(before) + " finished earlier, " + std::to_string(4 - before) + " to simulate"),
              std::string::npos)
        << resumed.err;
    EXPECT_EQ(testing_files::readFileText(killed / "campaign.csv"), testing_files::readFileText(dir / "straight" / "campaign.csv"));
}

TEST_F(CampaignCommand, ASaltelliDesignGivesSobolIndicesAndAParameterThatCannotActHasNone) {
    // The rear obstacle contact acts only once the rear wheels reach the obstacle, after
    // the front impact's peak pk1: the runs that differ only in it are identical up to
    // then, so its first-order and total indices for pk1 are exactly zero, while the front
    // ground contact, the spring the front axle lands on, moves pk1.
    const std::string test = shortTest();
    const std::string file = (dir / "sensitivity-plan.json").string();
    writeFileAtomically(file, R"({"design": {"vehicle": ")" + synthetic::kBundledVehicle + R"(", "test": ")" + test +
                                  R"(", "method": "saltelli", "samples": 3, "bootstrap": 50, "parameters": [
        {"name": "contact.front.ground.stiffness", "lower": 4e6, "upper": 8e6},
        {"name": "contact.rear.obstacle.stiffness", "lower": 3.6e6, "upper": 1.44e7}]}})");
    const auto r = run({"campaign", "--plan", file, "--out", (dir / "out").string(), "--jobs", "2"}, "saltelli");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream table(testing_files::readFileText((dir / "out" / "campaign.csv").string()));
    std::string line;
    int rows = -1;
    while (std::getline(table, line)) ++rows;
    EXPECT_EQ(rows, 3 * (2 + 2));  // N (p + 2)
    const nlohmann::json s = readJsonFile((dir / "out" / "sensitivity.json").string());
    EXPECT_EQ(s.at("base_samples"), 3);
    const nlohmann::json& pk1 = s.at("outputs").at("pk1_mps2").at("parameters");
    ASSERT_EQ(pk1.size(), 2u);
    EXPECT_EQ(pk1[1].at("parameter"), "contact.rear.obstacle.stiffness");
    EXPECT_EQ(pk1[1].at("total").get<double>(), 0.0);
    EXPECT_EQ(pk1[1].at("first_order").get<double>(), 0.0);
    EXPECT_GT(pk1[0].at("total").get<double>(), 0.1);
    for (const char* output : {"pk2_mps2", "hub_peak_N", "hub_del_m5_N"})
        EXPECT_TRUE(s.at("outputs").at(output).contains("parameters")) << output;
    // The charts: one per result, three to a page, the parameters named under the bars.
    const testing_process::Result text =
        testing_process::runShellCommand("pdftotext '" + (dir / "out" / "sensitivity.pdf").string() + "' -");
    ASSERT_EQ(text.code, 0);
    for (const char* word : {"Sobol indices", "pk1_mps2", "hub_del_m5_N", "contact.rear.obstacle.stiffness", "page 2 / 2"})
        EXPECT_NE(text.out.find(word), std::string::npos) << word;
}

TEST_F(CampaignCommand, UnderMpirunTheRanksShareTheCasesAndTheTableIsTheSame) {
#ifndef FORKBENCH_WITH_MPI
    GTEST_SKIP() << "this forkbench is built without MPI (FORKBENCH_MPI=OFF or no MPI found)";
#else
    // Five cases of different cost (speeds) over rank 0 and two worker ranks with two
    // threads each, against the plain threaded run: the same table, every case once.
    const std::string test = shortTest();
    std::string cases;
    for (int k = 0; k < 5; ++k)
        cases += (k ? "," : "") + aCase("v" + std::to_string(k), R"(, "overrides": {"speed_kmh": )" + std::to_string(9 + k) + "}", test);
    const std::string p = plan(cases);
    const auto threads = run({"campaign", "--plan", p, "--out", (dir / "threads").string(), "--jobs", "2"}, "threads");
    ASSERT_EQ(threads.code, 0) << threads.err;
    const std::string mpirun = std::string(FORKBENCH_MPIEXEC) + " -np 3 --oversubscribe --allow-run-as-root '" +
                               FORKBENCH_EXECUTABLE + "' campaign --plan '" + p + "' --out '" + (dir / "mpi").string() +
                               "' --jobs 2";
    const testing_process::Result r = testing_process::runShellCommand(mpirun);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_NE(r.out.find("on 4 threads of 2 MPI worker ranks"), std::string::npos) << r.out;
    // One summary line: only rank 0 reports.
    std::size_t lines = 0;
    for (std::size_t at = r.out.find("campaign: 5 cases"); at != std::string::npos; at = r.out.find("campaign: 5 cases", at + 1))
        ++lines;
    EXPECT_EQ(lines, 1u) << r.out;
    EXPECT_EQ(testing_files::readFileText((dir / "mpi" / "campaign.csv").string()),
              testing_files::readFileText((dir / "threads" / "campaign.csv").string()));
    for (int k = 0; k < 5; ++k) EXPECT_TRUE(fs::exists(dir / "mpi" / "cases" / ("v" + std::to_string(k)) / "result.json"));
    // A bad plan under mpirun: every rank refuses it, nothing is written, the job fails.
    const std::string bad = (dir / "bad.json").string();
    writeFileAtomically(bad, "{\"cases\": []}");
    const testing_process::Result refused = testing_process::runShellCommand(
        std::string(FORKBENCH_MPIEXEC) + " -np 2 --oversubscribe --allow-run-as-root '" + FORKBENCH_EXECUTABLE +
        "' campaign --plan '" + bad + "' --out '" + (dir / "bad").string() + "'");
    EXPECT_NE(refused.code, 0);
    EXPECT_FALSE(fs::exists(dir / "bad" / "campaign.csv"));
#endif
}

#ifdef FORKBENCH_WITH_MPI
namespace {
/// The pid of the forkbench process that is MPI rank `rank` and writes into `outFolder`
/// (its command line names it), or 0.
pid_t findRank(int rank, const std::string& outFolder) {
    const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
    for (const auto& entry : fs::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) continue;
        std::string cmdline = testing_files::readFileText(entry.path() / "cmdline");
        const std::string program = cmdline.substr(0, cmdline.find('\0'));
        std::replace(cmdline.begin(), cmdline.end(), '\0', ' ');
        if (fs::path(program).filename() != "forkbench" || cmdline.find(outFolder) == std::string::npos) continue;
        std::string environment = testing_files::readFileText(entry.path() / "environ");
        std::replace(environment.begin(), environment.end(), '\0', '\n');
        if (("\n" + environment).find("\n" + wanted + "\n") != std::string::npos) return std::stoi(name);
    }
    return 0;
}
}  // namespace
#endif

/// Under mpirun, four cases on two worker ranks; once two have finished, `kill` ends the job
/// (SIGKILL of a rank or of mpirun: no clean-up of any kind); a resumed run under mpirun
/// simulates only the missing cases, and the table is the uninterrupted run's.
/// `interrupts`: the kill stops the cases at once. A killed mpirun does not: its orphaned
/// ranks finish the cases they hold (and may hand out more) before they notice it is gone,
/// so there may be nothing left to resume.
void killAndResume(CampaignCommand& t, const std::string& whom, bool interrupts,
                   const std::function<void(pid_t job, const fs::path& out)>& kill) {
#ifdef FORKBENCH_WITH_MPI
    const std::string p = t.fourSpeedsPlan();
    const fs::path& dir = t.dir;
    const auto straight = t.run({"campaign", "--plan", p, "--out", (dir / "straight").string()}, "straight");
    ASSERT_EQ(straight.code, 0) << straight.err;

    const fs::path killed = dir / ("killed_" + whom);
    const pid_t job = testing_process::spawnProgram(
        FORKBENCH_MPIEXEC,
        {"-np", "3", "--oversubscribe", "--allow-run-as-root", FORKBENCH_EXECUTABLE, "campaign", "--plan", p, "--out",
         killed.string()},
        (dir / "killed.out").string(), (dir / "killed.err").string());
    CampaignCommand::waitForFinishedCases(killed, 2);
    kill(job, killed);
    EXPECT_NE(testing_process::waitExitCode(job), 0);
    // No rank outlives the job for long (an orphaned rank notices that its launcher is gone).
    auto ranksLeft = [&] { return findRank(0, killed.string()) + findRank(1, killed.string()) + findRank(2, killed.string()); };
    for (int i = 0; i < 300 && ranksLeft(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_EQ(ranksLeft(), 0) << "a rank outlived the killed job by 15 s";
    const int before = CampaignCommand::finishedCases(killed);
    if (interrupts) {
        ASSERT_LT(before, 4) << "the campaign finished before it was killed: nothing was resumed";
        EXPECT_FALSE(fs::exists(killed / "campaign.csv"));
    }

    const testing_process::Result resumed = testing_process::runShellCommand(
        std::string(FORKBENCH_MPIEXEC) + " -np 3 --oversubscribe --allow-run-as-root '" + FORKBENCH_EXECUTABLE +
        "' campaign --plan '" + p + "' --out '" + killed.string() + "' --resume");
    ASSERT_EQ(resumed.code, 0) << resumed.out;
    EXPECT_NE(resumed.out.find(std::to_string(before) + " finished earlier, " + std::to_string(4 - before) + " to simulate"),
              std::string::npos)
        << resumed.out;
    EXPECT_EQ(testing_files::readFileText(killed / "campaign.csv"), testing_files::readFileText(dir / "straight" / "campaign.csv"));
#endif
}

TEST_F(CampaignCommand, UnderMpirunAKilledWorkerRankEndsTheJobAndAResumeCompletesTheTable) {
#ifndef FORKBENCH_WITH_MPI
    GTEST_SKIP() << "this forkbench is built without MPI (FORKBENCH_MPI=OFF or no MPI found)";
#else
    killAndResume(*this, "rank", true, [&](pid_t, const fs::path& out) {
        const pid_t worker = findRank(1, out.string());
        ASSERT_NE(worker, 0) << "no rank 1 found";
        ::kill(worker, SIGKILL);
    });
#endif
}

TEST_F(CampaignCommand, UnderMpirunAKilledMpirunEndsEveryRankAndAResumeCompletesTheTable) {
#ifndef FORKBENCH_WITH_MPI
    GTEST_SKIP() << "this forkbench is built without MPI (FORKBENCH_MPI=OFF or no MPI found)";
#else
    killAndResume(*this, "launcher", false, [&](pid_t job, const fs::path&) { ::kill(job, SIGKILL); });
#endif
}

namespace {

/// A row of campaign.csv as cells (no quoted commas in these tables' numbers).
std::vector<std::string> cellsOf(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    return cells;
}

const std::string kBrakingTest = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-braking-16kmh-raised-load";

}  // namespace

TEST_F(CampaignCommand, ABrakingCampaignTabulatesTheStopAndItsDistanceFollowsThePedalsRamp) {
    // Two speeds of the bundled braking test. With the pedal ramped to full over tau and then
    // a steady deceleration a (the case's own mean fully developed deceleration), the distance
    // from the application is v^2 / (2 a) + v tau / 2 - a tau^2 / 24; a does not depend on
    // the speed (the brakes' torque limits it, not the speed).
    const std::string p = plan(aCase("v12", R"(, "overrides": {"speed_kmh": 12})", kBrakingTest) + "," +
                               aCase("v16", "", kBrakingTest));
    const auto r = run({"campaign", "--plan", p, "--out", (dir / "out").string()}, "braking");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream lines(testing_files::readFileText(dir / "out" / "campaign.csv"));
    std::string header;
    std::getline(lines, header);
    EXPECT_EQ(header, "case,status,speed_kmh,stopping_distance_m,mean_deceleration_mps2,peak_deceleration_mps2,"
                      "hub_peak_N,hub_peak_station,hub_del_m5_N,message");
    const double tau = readJsonFile(kBrakingTest + "/test.json")["braking"]["rise_time_s"].get<double>();
    std::vector<double> decelerations;
    for (std::string line; std::getline(lines, line);) {
        const std::vector<std::string> c = cellsOf(line);
        ASSERT_GE(c.size(), 9u) << line;
        EXPECT_EQ(c[1], "ok") << line;
        const double v = std::stod(c[2]) / 3.6, d = std::stod(c[3]), a = std::stod(c[4]);
        EXPECT_NEAR(d, v * v / (2 * a) + v * tau / 2 - a * tau * tau / 24, 0.01 * d) << line;
        EXPECT_GE(std::stod(c[5]), a) << line;  // the peak at least the mean
        decelerations.push_back(a);
    }
    ASSERT_EQ(decelerations.size(), 2u);
    EXPECT_NEAR(decelerations[0], decelerations[1], 0.01 * decelerations[1]);
    EXPECT_TRUE(fs::exists(dir / "out" / "cases" / "v12" / "motion.csv"));
}

TEST_F(CampaignCommand, APlanMixingTestKindsOrGivingALiftCycleASpeedIsABadPlan) {
    const std::string mixed = plan(aCase("bump", "", shortTest()) + "," + aCase("brake", "", kBrakingTest));
    const auto r = run({"campaign", "--plan", mixed, "--out", (dir / "out").string()}, "mixed");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("plan.json: cases[1]: a braking test"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("among bump tests"), std::string::npos) << r.err;
    const std::string lift = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-lift-cycle-2t";
    const auto s = run({"campaign", "--plan", plan(aCase("lift", R"(, "overrides": {"speed_kmh": 5})", lift)), "--out",
                        (dir / "out").string()},
                       "lift");
    EXPECT_EQ(s.code, 2);
    // The overridden test.json is read again: the test reader names the field and why.
    EXPECT_NE(s.err.find("plan.json: cases[0]: "), std::string::npos) << s.err;
    EXPECT_NE(s.err.find("speed_kmh: a lift cycle is run standing"), std::string::npos) << s.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST_F(CampaignCommand, ALiftCycleCampaignTabulatesTheLiftAndTheStopThatTakesALoweredLoad) {
    // The bundled lift cycle reaches no end; lowered onto the stage's bottom buffers, the
    // drained column leaves them the stage and everything it carries (forks, carriage,
    // payload) at rest, and the landing hits harder than that.
    const std::string data = std::string(FORKBENCH_DATA_DIR) + "/tests/";
    const std::string p = plan(aCase("cycle", "", data + "traigo80-lift-cycle-2t") + "," +
                               aCase("stop", "", data + "traigo80-lowering-onto-stop-2t"));
    const auto r = run({"campaign", "--plan", p, "--out", (dir / "out").string()}, "lift");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream lines(testing_files::readFileText(dir / "out" / "campaign.csv"));
    std::string header, cycle, stop;
    std::getline(lines, header);
    std::getline(lines, cycle);
    std::getline(lines, stop);
    EXPECT_EQ(header, "case,status,max_lift_m,max_lift_speed_mps,peak_pressure_Pa,max_chain_tension_N,"
                      "peak_stop_force_N,hub_peak_N,hub_peak_station,hub_del_m5_N,message");
    const VehicleSpec v = readVehicleSpec(synthetic::kBundledVehicle);
    double carried = readJsonFile(data + "traigo80-lowering-onto-stop-2t/test.json")["payload"]["mass_kg"].get<double>();
    for (const char* body : {"inner_mast", "carriage", "forks"})
        for (const SolidPart& part : v.body(body).parts) carried += part.mass_kg;
    EXPECT_EQ(std::stod(cellsOf(cycle).at(6)), 0.0) << cycle;
    EXPECT_GT(std::stod(cellsOf(stop).at(6)), carried * v.gravity_mps2) << stop;
    EXPECT_GT(std::stod(cellsOf(cycle).at(2)), 1.0) << cycle;  // lifted above a metre
}

TEST_F(CampaignCommand, APayloadOverrideChangesTheLiftPressureAtRestByItsWeightOverThePistons) {
    // Duplex statics, p = (W_s + 2 W_c) / (n A) with n = 2 cylinders: a payload heavier by dm
    // raises the pressure at rest by 2 dm g / (2 A) = dm g / A.
    const std::string lift = std::string(FORKBENCH_DATA_DIR) + "/tests/traigo80-lift-cycle-2t";
    const std::string p = plan(aCase("light", R"(, "overrides": {"payload.mass_kg": 1000})", lift) + "," + aCase("file", "", lift));
    const auto r = run({"campaign", "--plan", p, "--out", (dir / "out").string()}, "payload");
    ASSERT_EQ(r.code, 0) << r.err;
    std::istringstream lines(testing_files::readFileText(dir / "out" / "campaign.csv"));
    std::string header, light, file;
    std::getline(lines, header);
    std::getline(lines, light);
    std::getline(lines, file);
    EXPECT_EQ(header.rfind("case,status,payload.mass_kg,max_lift_m,", 0), 0u) << header;
    EXPECT_EQ(light.rfind("light,ok,1000,", 0), 0u) << light;
    EXPECT_EQ(file.rfind("file,ok,2000,", 0), 0u) << file;  // the test's own payload
    auto startPressure = [&](const char* c) {
        return readJsonFile((dir / "out" / "cases" / c / "summary.json").string())["lift"]["start_pressure_Pa"].get<double>();
    };
    const VehicleSpec v = readVehicleSpec(synthetic::kBundledVehicle);
    const double hand = 1000 * v.gravity_mps2 / v.mast.lift.cylinder.piston_area_m2;
    EXPECT_NEAR(startPressure("file") - startPressure("light"), hand, 0.005 * hand);
    // No payload to make heavier: a bad plan.
    const auto bad = run({"campaign", "--plan", plan(aCase("bump", R"(, "overrides": {"payload.mass_kg": 500})", shortTest())),
                          "--out", (dir / "bad").string()},
                         "nopayload");
    EXPECT_EQ(bad.code, 2);
    EXPECT_NE(bad.err.find("cases[0].overrides.payload.mass_kg: the test carries no payload"), std::string::npos) << bad.err;
}
