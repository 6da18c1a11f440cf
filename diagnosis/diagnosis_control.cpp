#include "diagnosis/diagnosis_control.h"
#include "diagnosis/diagnosis_candidate.h"
#include "common/errors.h"
#include "common/parallel_for.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace forkbench {

namespace {

/// What a parameter acts on, aliases resolved ("stiffness" and "K" of an IMPACT contact
/// are one term).
std::string termKey(const BoundParameter& b) {
    const ParameterName& n = b.parts;
    return n.kind + "|" + n.axle + "|" + n.surface + "|" + (b.contact ? std::string(b.contact->name) : n.term) + "|" +
           n.body + "|" + n.part;
}

/// The spec's entry with its bounds made absolute from the map (so the control's map
/// resolves them on the same values whatever the warm start).
ParameterSpec absolute(const ParameterSpec& p, const BoundParameter& b) {
    ParameterSpec a = p;
    a.lower = b.lower;
    a.upper = b.upper;
    a.lowerFactor = a.upperFactor = a.lowerOffset = a.upperOffset = std::nullopt;
    a.scale = b.scale;
    return a;
}

CalibrationSpec withParameters(const CalibrationSpec& base, const std::vector<ParameterSpec>& extra) {
    CalibrationSpec s = base;
    for (const ParameterSpec& p : extra) s.parameters.push_back(p);
    return s;
}

}  // namespace

CalibrationSpec controlPool(const ParameterMap& baseMap,
                            const std::optional<VehicleCalibrationRecord>& record, const std::string& vehicleFile,
                            const VehicleSpec& vehicle) {
    CalibrationSpec candidates;
    if (record) {
        candidates = record->notIdentified;
    } else {
        candidates = readDefaultRecordCalibrationSpec();
        appendVehicleUnknowns(candidates, vehicleFile);
    }
    CalibrationSpec pool;
    pool.file = candidates.file;
    if (candidates.parameters.empty()) return pool;
    const ParameterMap map(candidates, vehicle);
    std::set<std::string> taken;
    for (const BoundParameter& b : baseMap.parameters()) taken.insert(termKey(b));
    for (std::size_t i = 0; i < map.size(); ++i) {
        const BoundParameter& b = map.parameters()[i];
        if (!taken.insert(termKey(b)).second) continue;
        pool.parameters.push_back(absolute(candidates.parameters[i], b));
    }
    return pool;
}

std::vector<PoolSensitivity> rankPool(const VehicleSpec& vehicle, const CalibrationSpec& base,
                                      const std::vector<double>& warm, const CalibrationSpec& pool,
                                      const DiagnosisData& data, double baseHeldoutMs, long stepBudget, int jobs) {
    std::vector<PoolSensitivity> out(pool.parameters.size());
    parallelFor(out.size(), jobs, [&](std::size_t i) {
        PoolSensitivity& s = out[i];
        s.name = pool.parameters[i].name;
        const CalibrationSpec spec = withParameters(base, {pool.parameters[i]});
        const ParameterMap map(spec, vehicle);
        std::vector<double> start = warm;
        start.push_back(map.initialPhysical().back());
        const CandidateModel model(vehicle, map, start, "", 1);
        std::vector<double> z(start.size(), 0.0);
        s.step = 0.25;
        if (s.step > model.upperBounds().back()) s.step = -0.25;  // at its upper bound: probe downwards
        z.back() = s.step;
        const Evaluation e = evaluateCandidate(model, data, model.toPhysical(z), stepBudget);
        s.ok = e.ok;
        s.failure = e.failure;
        s.heldoutMsChange = e.ok ? e.values.signalResidual - baseHeldoutMs : 0.0;
    });
    std::stable_sort(out.begin(), out.end(), [](const PoolSensitivity& a, const PoolSensitivity& b) {
        if (a.ok != b.ok) return a.ok;
        return std::abs(a.heldoutMsChange) > std::abs(b.heldoutMsChange);
    });
    return out;
}

CalibrationSpec controlSpec(const CalibrationSpec& base, const CalibrationSpec& pool,
                            const std::vector<PoolSensitivity>& ranked, int k) {
    std::vector<ParameterSpec> chosen;
    for (const PoolSensitivity& s : ranked) {
        if (static_cast<int>(chosen.size()) >= k || !s.ok) break;
        for (const ParameterSpec& p : pool.parameters)
            if (p.name == s.name) chosen.push_back(p);
    }
    return withParameters(base, chosen);
}

}  // namespace forkbench
