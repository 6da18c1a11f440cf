#include "campaign/campaign_plan.h"

#include "bench/vehicle_file.h"
#include "campaign/design_of_experiments.h"
#include "campaign/sobol_indices.h"
#include "common/errors.h"
#include "common/json_input.h"
#include "common/number_format.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

namespace forkbench {

namespace {

namespace fs = std::filesystem;

constexpr long kMaxCases = 100000;
/// The Latin hypercube's seed when the plan gives none (any fixed value: reproducible).
constexpr int kDefaultLhsSeed = 1;

std::string resolvePath(const std::string& planFile, const std::string& path) {
    const fs::path p(path);
    return (p.is_absolute() ? p : fs::path(planFile).parent_path() / p).lexically_normal().string();
}

std::string checkedVehicle(const JsonObject& o, const std::string& planFile) {
    const std::string file = resolvePath(planFile, o.getString("vehicle"));
    if (!fs::is_regular_file(file)) throw InputError(o.where("vehicle") + ": no such vehicle file " + file);
    return file;
}

std::string checkedTest(const JsonObject& o, const std::string& planFile) {
    const std::string folder = resolvePath(planFile, o.getString("test"));
    if (!fs::is_regular_file(fs::path(folder) / "test.json"))
        throw InputError(o.where("test") + ": " + folder + " holds no test.json");
    return folder;
}

/// A name -> number object: calibration parameters go to `overrides`, test fields to `testOverrides`.
void readOverrides(const JsonObject& o, const std::string& key, CampaignCase& c) {
    if (!o.has(key)) return;
    const JsonObject values = o.getObject(key);
    for (const auto& [name, value] : values.raw().items()) {
        const double x = values.getNumber(name);
        (isCampaignTestField(name) ? c.testOverrides : c.overrides).push_back({name, x});
    }
}

/// case_<index + 1>, zero-padded to the width of `count`: the folders sort in plan order.
std::string numberedCaseId(std::size_t index, std::size_t count) {
    const std::string number = std::to_string(index + 1);
    const std::size_t width = std::to_string(count).size();
    return "case_" + std::string(width - number.size(), '0') + number;
}

std::string caseName(const JsonObject& o, std::size_t index, std::size_t count) {
    if (!o.has("name")) return numberedCaseId(index, count);
    const std::string name = o.getString("name");
    const bool ok = !name.empty() && name != "." && name != ".." && std::all_of(name.begin(), name.end(), [](char ch) {
        return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.';
    });
    if (!ok) throw InputError(o.where("name") + ": \"" + name + "\": a case name takes letters, digits, '-', '_' and '.' (it names a folder)");
    return name;
}

std::vector<CampaignCase> readCases(const JsonObject& plan) {
    std::vector<CampaignCase> out;
    const std::vector<JsonObject> cases = plan.getObjectArray("cases");
    if (cases.empty()) throw InputError(plan.where("cases") + ": the list is empty");
    if (static_cast<long>(cases.size()) > kMaxCases)
        throw InputError(plan.where("cases") + ": " + std::to_string(cases.size()) + " cases, at most " + std::to_string(kMaxCases));
    std::set<std::string> names;
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const JsonObject& o = cases[i];
        CampaignCase c;
        c.field = o.path();
        c.id = caseName(o, i, cases.size());
        if (!names.insert(c.id).second) throw InputError(o.where("name") + ": \"" + c.id + "\" names an earlier case too");
        c.vehicleFile = checkedVehicle(o, plan.file());
        c.testFolder = checkedTest(o, plan.file());
        if (o.has("sections")) {
            const JsonObject sections = o.getObject("sections");
            for (const auto& [key, value] : sections.raw().items()) {
                if (key == "bodies" || !isSubsystemSection(key))
                    throw InputError(sections.where(key) + ": not a replaceable section (tyre_contacts, bushings, joints, "
                                     "wheel_stations, sensors)");
                const std::string file = sections.getString(key);
                if (!fs::is_regular_file(fs::path(c.vehicleFile).parent_path() / file))
                    throw InputError(sections.where(key) + ": no such file " +
                                     (fs::path(c.vehicleFile).parent_path() / file).lexically_normal().string() +
                                     " (relative to the vehicle file)");
                c.sections[key] = file;
            }
        }
        readOverrides(o, "overrides", c);
        o.rejectUnknownKeys();
        out.push_back(std::move(c));
    }
    return out;
}

struct DesignParameter {
    std::string name;
    double lower = 0, upper = 0;
};

std::vector<CampaignCase> readDesign(const JsonObject& plan, std::string& method, SensitivityStudy& study) {
    const JsonObject d = plan.getObject("design");
    method = d.getChoice("method", {"grid", "lhs", "sobol", "saltelli"});
    const std::string vehicle = checkedVehicle(d, plan.file());
    const std::string test = checkedTest(d, plan.file());
    std::vector<DesignParameter> parameters;
    std::set<std::string> names;
    const std::vector<JsonObject> list = d.getObjectArray("parameters");
    if (list.empty()) throw InputError(d.where("parameters") + ": the list is empty");
    for (const JsonObject& p : list) {
        DesignParameter dp{p.getString("name"), p.getNumber("lower"), p.getNumber("upper")};
        if (!(dp.lower < dp.upper))
            throw InputError(p.where("upper") + ": " + formatNumber(dp.upper) + " must be above lower " + formatNumber(dp.lower));
        if (!names.insert(dp.name).second) throw InputError(p.where("name") + ": \"" + dp.name + "\" is sampled twice");
        p.rejectUnknownKeys();
        parameters.push_back(dp);
    }
    const int dims = static_cast<int>(parameters.size());
    const int samples = d.getInteger("samples", 1, static_cast<int>(kMaxCases));
    std::vector<std::vector<double>> unit;
    if (method == "grid") {
        if (samples > 1000) throw InputError(d.where("samples") + ": " + std::to_string(samples) + " levels per parameter, at most 1000");
        if (std::pow(static_cast<double>(samples), dims) > kMaxCases)
            throw InputError(d.where("samples") + ": " + std::to_string(samples) + "^" + std::to_string(dims) +
                             " grid points, at most " + std::to_string(kMaxCases));
        unit = fullGridDesign(dims, samples);
    } else if (method == "lhs") {
        const int seed = d.has("seed") ? d.getInteger("seed", 0, 2147483647) : kDefaultLhsSeed;
        unit = latinHypercubeDesign(dims, samples, static_cast<std::uint64_t>(seed));
    } else if (method == "saltelli") {
        if (samples < 2) throw InputError(d.where("samples") + ": " + std::to_string(samples) + " base samples, at least 2");
        if (static_cast<double>(samples) * (dims + 2) > kMaxCases)
            throw InputError(d.where("samples") + ": " + std::to_string(samples) + " base samples x (" +
                             std::to_string(dims) + " parameters + 2) runs, at most " + std::to_string(kMaxCases));
        for (const DesignParameter& p : parameters) study.parameters.push_back(p.name);
        study.baseSamples = samples;
        if (d.has("seed")) study.seed = static_cast<std::uint64_t>(d.getInteger("seed", 0, 2147483647));
        if (d.has("bootstrap")) study.bootstrapResamples = d.getInteger("bootstrap", 10, 100000);
        unit = saltelliDesign(dims, samples);
    } else {
        unit = sobolDesign(dims, samples);
    }
    if (method != "lhs" && method != "saltelli") d.allow("seed");
    d.rejectUnknownKeys();
    std::vector<CampaignCase> out;
    for (std::size_t i = 0; i < unit.size(); ++i) {
        CampaignCase c;
        c.id = numberedCaseId(i, unit.size());
        c.field = "design (point " + std::to_string(i + 1) + ")";
        c.vehicleFile = vehicle;
        c.testFolder = test;
        for (std::size_t j = 0; j < parameters.size(); ++j) {
            const DesignParameter& p = parameters[j];
            const NamedValue v{p.name, p.lower + (p.upper - p.lower) * unit[i][j]};
            (isCampaignTestField(p.name) ? c.testOverrides : c.overrides).push_back(v);
        }
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace

bool isCampaignTestField(const std::string& name) {
    return std::find(kCampaignTestFields.begin(), kCampaignTestFields.end(), name) != kCampaignTestFields.end();
}

CampaignPlan readCampaignPlan(const std::string& path) {
    const nlohmann::json doc = readJsonFile(path);
    const JsonObject plan(doc, path, "");
    CampaignPlan out;
    out.file = path;
    out.description = plan.getString("description", "");
    if (plan.has("cases") == plan.has("design"))
        throw InputError(path + ": a plan has either \"cases\" or \"design\", not " + (plan.has("cases") ? "both" : "neither"));
    if (plan.has("cases")) {
        out.method = "cases";
        out.cases = readCases(plan);
    } else {
        out.cases = readDesign(plan, out.method, out.sensitivity);
    }
    plan.rejectUnknownKeys();
    for (const CampaignCase& c : out.cases)
        for (const auto* list : {&c.overrides, &c.testOverrides})
            for (const NamedValue& v : *list)
                if (std::find(out.inputNames.begin(), out.inputNames.end(), v.name) == out.inputNames.end())
                    out.inputNames.push_back(v.name);
    return out;
}

}  // namespace forkbench
