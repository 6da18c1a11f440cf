#include "campaign/campaign_run.h"

#include "campaign/campaign_case.h"
#include "campaign/campaign_plan.h"
#include "campaign/case_results.h"
#include "campaign/sensitivity_output.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/message_text.h"
#include "common/number_format.h"
#include "common/output_folder.h"
#include "common/parallel_for.h"
#include "common/remote_work.h"
#include "common/byte_message.h"
#include "common/stopwatch.h"
#include "reports/sensitivity_report.h"
#include "reports/simulation_outputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <optional>

namespace forkbench {

namespace {

namespace fs = std::filesystem;

/// What the campaign keeps of a case between its check and its run: a case is built again
/// where it runs, so a design of many cases never holds every vehicle in memory at once.
struct CheckedCase {
    std::string inputFingerprint;
    TestKind kind = TestKind::Bump;              ///< its test's: the table's columns
    double speed_kmh = 0, obstacleHeight_m = 0, payload_kg = 0;  ///< the test fields' values (the table's inputs)
};

CheckedCase checkCase(const CampaignCase& c, const std::string& planFile) {
    const PreparedCase p = prepareCase(c, planFile);
    return {p.inputFingerprint, p.test.kind, p.test.speed_kmh, p.test.obstacle.height_m, p.test.payload.mass_kg};
}

/// The one test kind of the plan's cases: the table holds one kind's figures.
TestKind campaignKind(const CampaignPlan& plan, const std::vector<CheckedCase>& checked) {
    for (std::size_t i = 1; i < checked.size(); ++i)
        if (checked[i].kind != checked[0].kind)
            throw InputError(plan.file + ": " + plan.cases[i].field + ": a " + toString(checked[i].kind) + " test (" +
                             plan.cases[i].testFolder + ") among " + toString(checked[0].kind) +
                             " tests: a campaign's table holds one test kind's figures");
    return checked.empty() ? TestKind::Bump : checked[0].kind;
}

/// One row of the table, as result.json keeps it.
struct CaseRow {
    std::string status = "failed";
    std::vector<std::string> results;  ///< caseResultColumns(kind), empty for a failed case
    std::string message;
    double wall_s = 0;
};

nlohmann::json rowJson(const CampaignCase& c, const PreparedCase& p, const CaseRow& row) {
    nlohmann::json results = nlohmann::json::object();
    for (std::size_t k = 0; k < row.results.size(); ++k) results[caseResultColumns(p.test.kind)[k]] = row.results[k];
    return {{"case", c.id},
            {"status", row.status},
            {"input_fingerprint", p.inputFingerprint},
            {"results", results},
            {"message", row.message}};
}

/// Where a case's files go: <out>/cases/<id>.
std::string caseFolder(const std::string& outFolder, const CampaignCase& c) {
    return (fs::path(outFolder) / "cases" / c.id).string();
}

/// A row as a worker rank sends it to rank 0 (remote_work.h).
std::string rowMessage(const CaseRow& row) {
    return nlohmann::json{{"status", row.status}, {"results", row.results}, {"message", row.message}, {"wall_s", row.wall_s}}
        .dump();
}

CaseRow rowFromMessage(const std::string& text) {
    const nlohmann::json j = nlohmann::json::parse(text);
    CaseRow row;
    row.status = j.at("status").get<std::string>();
    row.results = j.at("results").get<std::vector<std::string>>();
    row.message = j.at("message").get<std::string>();
    row.wall_s = j.at("wall_s").get<double>();
    return row;
}

/// A finished row of an earlier run with the same inputs, if result.json holds one.
std::optional<CaseRow> finishedRow(const std::string& folder, const CheckedCase& p) {
    const fs::path file = fs::path(folder) / "result.json";
    if (!fs::is_regular_file(file)) return std::nullopt;
    try {
        const nlohmann::json j = readJsonFile(file.string());
        if (j.at("input_fingerprint").get<std::string>() != p.inputFingerprint) return std::nullopt;
        CaseRow row;
        row.status = j.at("status").get<std::string>();
        row.message = j.at("message").get<std::string>();
        if (row.status == "ok")
            for (const std::string& column : caseResultColumns(p.kind))
                row.results.push_back(j.at("results").at(column).get<std::string>());
        const fs::path timing = fs::path(folder) / "timing.json";
        if (fs::is_regular_file(timing)) row.wall_s = readJsonFile(timing.string()).value("wall_time_s", 0.0);
        return row;
    } catch (const std::exception&) {
        return std::nullopt;  // a damaged record: simulate the case again
    }
}

CaseRow runCase(const CampaignCase& c, const std::string& planFile, const std::string& folder) {
    const Stopwatch clock;
    const PreparedCase p = prepareCase(c, planFile);  // checked before the campaign started
    CaseRow row;
    fs::create_directories(folder);
    removeEarlierResults(folder, {"result.json"});
    removeSimulationOutputs(folder);
    writeJsonFile((fs::path(folder) / "case.json").string(), caseJson(c, p));
    try {
        switch (p.test.kind) {
            case TestKind::Bump: {
                const SimulationOutcome o = simulateBumpTest(p.vehicle, p.test);
                writeSimulationOutputs(folder, p.vehicle, p.test, o);
                row.results = caseResultCells(p.vehicle, o);
                break;
            }
            case TestKind::Braking: {
                const BrakingOutcome o = simulateBrakingTest(p.vehicle, p.test);
                writeBrakingOutputs(folder, p.vehicle, p.test, o);
                row.results = caseResultCells(p.vehicle, o);
                break;
            }
            case TestKind::LiftCycle: {
                const LiftCycleOutcome o = simulateLiftCycle(p.vehicle, p.test);
                writeLiftCycleOutputs(folder, p.vehicle, p.test, o);
                row.results = caseResultCells(p.vehicle, o);
                break;
            }
        }
        row.status = "ok";
    } catch (const std::exception& e) {  // a failed case is a row, not a lost campaign
        row.message = e.what();
        writeJsonFile((fs::path(folder) / "timing.json").string(), nlohmann::json{{"wall_time_s", clock.elapsed_s()}});
    }
    row.wall_s = clock.elapsed_s();
    writeJsonFile((fs::path(folder) / "result.json").string(), rowJson(c, p, row));  // last: the case is finished
    return row;
}

/// A test field's value in the case's test (the file's where the case does not override it).
std::string testFieldCell(const std::string& name, const CheckedCase& c) {
    if (name == "speed_kmh") return formatNumber(c.speed_kmh);
    if (name == "payload.mass_kg") return formatNumber(c.payload_kg);
    return formatNumber(c.obstacleHeight_m);
}

std::string tableText(const CampaignPlan& plan, const std::vector<CheckedCase>& checked, const std::vector<CaseRow>& rows,
                      TestKind kind) {
    const std::vector<std::string>& columns = caseResultColumns(kind);
    std::string text = "case,status";
    for (const std::string& name : plan.inputNames) text += "," + name;
    for (const std::string& column : columns) text += "," + column;
    text += ",message\n";
    for (std::size_t i = 0; i < rows.size(); ++i) {
        const CampaignCase& c = plan.cases[i];
        text += c.id + "," + rows[i].status;
        for (const std::string& name : plan.inputNames) {
            std::string cell = isCampaignTestField(name) ? testFieldCell(name, checked[i]) : "";
            for (const auto* list : {&c.overrides, &c.testOverrides})
                for (const NamedValue& v : *list)
                    if (v.name == name) cell = formatNumber(v.value);
            text += "," + cell;
        }
        for (std::size_t k = 0; k < columns.size(); ++k)
            text += "," + (k < rows[i].results.size() ? rows[i].results[k] : std::string());
        text += "," + asCsvCell(rows[i].message) + "\n";
    }
    return text;
}

/// Per case the sensitivity outputs' values, NaN where a case failed or left a cell empty.
std::vector<std::vector<double>> outputValues(const std::vector<CaseRow>& rows, TestKind kind) {
    const std::vector<std::string>& columns = caseResultColumns(kind);
    std::vector<std::vector<double>> out;
    for (const CaseRow& row : rows) {
        std::vector<double> v;
        for (const SensitivityOutput& output : campaignSensitivityOutputs(kind)) {
            const std::size_t k =
                static_cast<std::size_t>(std::find(columns.begin(), columns.end(), output.column) - columns.begin());
            const bool present = row.status == "ok" && k < row.results.size() && !row.results[k].empty();
            v.push_back(present ? std::stod(row.results[k]) : std::nan(""));
        }
        out.push_back(std::move(v));
    }
    return out;
}

/// The output folder, the cases run here or handed to the worker ranks (remote_work.h),
/// the table.
CampaignSummary runCases(const CampaignOptions& o, const CampaignPlan& plan, const std::vector<CheckedCase>& checked,
                         TestKind kind, const Stopwatch& clock) {
    auto say = [&](const std::string& m) {
        if (o.progress) o.progress(m);
    };
    const OutputFolderLock lock(o.outFolder, "campaign");
    // A resume keeps the case folders; the table and the timing are always made anew.
    removeEarlierResults(o.outFolder, {"campaign.csv", "timing.json", "sensitivity.json", "sensitivity.pdf"});
    if (!o.resume) removeEarlierResults(o.outFolder, {"cases"});

    RemoteWork* const remote = RemoteWork::active();
    CampaignSummary summary;
    summary.cases = plan.cases.size();
    std::vector<CaseRow> rows(plan.cases.size());
    std::vector<std::size_t> toRun;
    for (std::size_t i = 0; i < plan.cases.size(); ++i) {
        const std::string folder = caseFolder(o.outFolder, plan.cases[i]);
        if (o.resume)
            if (auto row = finishedRow(folder, checked[i])) {
                rows[i] = *row;
                ++summary.resumed;
                continue;
            }
        toRun.push_back(i);
    }
    say(o.planFile + " (" + (plan.method == "cases" ? std::string("a list of cases") : plan.method + " design") + "): " +
        std::to_string(plan.cases.size()) + " cases" +
        (summary.resumed ? ", " + std::to_string(summary.resumed) + " finished earlier" : "") + ", " +
        std::to_string(toRun.size()) + " to simulate on " +
        (remote ? std::to_string(remote->slots()) + " threads of " + std::to_string(remote->workerRanks()) +
                      " MPI worker ranks"
                : std::to_string(o.jobs) + " jobs"));
    std::mutex mutex;
    std::size_t done = 0;
    auto report = [&](std::size_t i) {
        ++done;
        say("case " + plan.cases[i].id + " (" + std::to_string(done) + "/" + std::to_string(toRun.size()) + "): " +
            rows[i].status +
            (rows[i].status == "ok" ? ", " + caseResultColumns(kind)[0] + " " + rows[i].results[0] : ": " + rows[i].message) +
            ", " +
            formatFixed(rows[i].wall_s, 1) + " s");
    };
    const std::string context = remoteContext({{"plan", o.planFile}, {"out", o.outFolder}});
    parallelFor(toRun.size(), simulationThreads(o.jobs), [&](std::size_t k) {
        const std::size_t i = toRun[k];
        const CampaignCase& c = plan.cases[i];
        CaseRow row = remote ? rowFromMessage(remote->call(kCampaignCaseTask, context, ByteWriter().put(std::uint64_t{i}).release()))
                             : runCase(c, plan.file, caseFolder(o.outFolder, c));
        std::lock_guard<std::mutex> guard(mutex);
        rows[i] = std::move(row);
        report(i);
    });
    for (const CaseRow& r : rows) summary.failed += r.status != "ok";
    writeFileAtomically((fs::path(o.outFolder) / "campaign.csv").string(), tableText(plan, checked, rows, kind));
    if (plan.method == "saltelli") {
        const nlohmann::json sensitivity = sensitivityJson(plan, campaignSensitivityOutputs(kind), outputValues(rows, kind));
        writeJsonFile((fs::path(o.outFolder) / "sensitivity.json").string(), sensitivity);
        writeSensitivityReport(sensitivity, (fs::path(o.outFolder) / "sensitivity.pdf").string(), o.generator);
    }
    summary.wallTime_s = clock.elapsed_s();
    nlohmann::json cases = nlohmann::json::object();
    for (std::size_t i = 0; i < rows.size(); ++i) cases[plan.cases[i].id] = rows[i].wall_s;
    writeJsonFile((fs::path(o.outFolder) / "timing.json").string(),
                  {{"wall_time_s", summary.wallTime_s}, {"cases_wall_time_s", cases}, {"jobs", o.jobs}});
    return summary;
}

}  // namespace

CampaignSummary runCampaign(const CampaignOptions& o) {
    const Stopwatch clock;
    if (o.jobs < 1) throw InputError("--jobs: " + std::to_string(o.jobs) + " must be at least 1");
    const CampaignPlan plan = readCampaignPlan(o.planFile);
    // Every case is built before anything runs: a bad override is a bad plan, found now.
    std::vector<CheckedCase> checked;
    for (const CampaignCase& c : plan.cases) checked.push_back(checkCase(c, plan.file));
    return runCases(o, plan, checked, campaignKind(plan, checked), clock);
}

std::string runCampaignCaseTask(const std::string& context, const std::string& payload) {
    /// The plan a worker reads once, and where its cases' folders go.
    struct WorkerPlan {
        CampaignPlan plan;
        std::string outFolder;
    };
    static ContextCache<WorkerPlan> plans;
    const std::shared_ptr<const WorkerPlan> w = plans.get(context, [](const std::string& text) {
        const nlohmann::json fields = readRemoteContext(text);
        return std::make_shared<const WorkerPlan>(
            WorkerPlan{readCampaignPlan(fields.at("plan").get<std::string>()), fields.at("out").get<std::string>()});
    });
    ByteReader in(payload, "campaign case task");
    const CampaignCase& c = w->plan.cases.at(static_cast<std::size_t>(in.get<std::uint64_t>()));
    try {
        return rowMessage(runCase(c, w->plan.file, caseFolder(w->outFolder, c)));
    } catch (const std::exception& e) {  // the case folder could not be written
        CaseRow failed;
        failed.message = e.what();
        return rowMessage(failed);
    }
}

}  // namespace forkbench
