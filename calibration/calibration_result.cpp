#include "calibration/calibration_result.h"

#include "bench/vehicle_file.h"
#include "common/file_output.h"
#include "common/number_format.h"

#include <cmath>

namespace forkbench {

double errorPct(double value, double measured) { return 100.0 * (value - measured) / measured; }

nlohmann::json targetJson(double measured, double initial, double calibrated, double tolerance_pct) {
    const double e = errorPct(calibrated, measured);
    return {{"measured", measured},
            {"initial", initial},
            {"calibrated", calibrated},
            {"initial_error_pct", errorPct(initial, measured)},
            {"error_pct", e},
            {"tolerance_pct", tolerance_pct},
            {"pass", std::fabs(e) <= tolerance_pct}};
}

nlohmann::json parameterJson(const BoundParameter& p, double calibrated) {
    return {{"name", p.name},
            {"unit", p.unit},
            {"scale", p.scale == ParameterScale::Log ? "log" : "linear"},
            {"initial", p.initial},
            {"calibrated", calibrated},
            {"lower", p.lower},
            {"upper", p.upper},
            {"change_pct", errorPct(calibrated, p.initial)}};
}

namespace {

nlohmann::json identifiabilityJson(const IdentifiabilityReport& r,
                                   const std::vector<std::vector<double>>* jacobian = nullptr) {
    nlohmann::json parameters = nlohmann::json::array();
    for (std::size_t j = 0; j < r.parameters.size(); ++j)
        parameters.push_back({{"name", r.parameters[j]}, {"sensitivity", r.sensitivity[j]},
                              {"identifiable", static_cast<bool>(r.identifiable[j])}});
    auto finiteOrNull = [](double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); };
    nlohmann::json j = {{"rows", r.rows},
            {"singular_values", r.singularValues},
            {"rank", r.rank},
            {"condition_number", finiteOrNull(r.condition)},
            {"full_condition_number", finiteOrNull(r.fullCondition)},
            {"parameters", parameters},
            {"warnings", r.warnings}};
    if (jacobian) j["jacobian"] = *jacobian;
    return j;
}

nlohmann::json parametersJson(const CalibrationResult& r, const ParameterMap& map) {
    nlohmann::json parameters = nlohmann::json::array();
    for (std::size_t j = 0; j < map.size(); ++j) {
        nlohmann::json row = parameterJson(map.parameters()[j], r.chosen.physical[j]);
        row["identifiable"] = static_cast<bool>(r.identifiabilityUsed->identifiable[j]);
        parameters.push_back(std::move(row));
    }
    return parameters;
}

nlohmann::json optimiserJson(const CalibrationResult& r, const CalibrationSpec& spec) {
    const OptimiserSpec& o = spec.optimiser;
    return {{"status", r.outcome.status},
            {"converged", r.outcome.converged},
            {"max_evaluations", r.maxEvaluations},
            {"stop_pk1_error_pct", r.kind == ObjectiveKind::Published ? o.stopPk1Error_pct : 0.0},
            {"constraint_tolerance_pct",
             r.kind == ObjectiveKind::Signal
                 ? nlohmann::json{{"pk2", o.pk2ConstraintTolerance_pct},
                                  {"pitch_hz", o.pitchConstraintTolerance_pct},
                                  {"pk1", o.pk1ConstraintTolerance_pct}}
                 : nlohmann::json{{"pk2", o.pk2ConstraintTolerance_pct},
                                  {"pitch_hz", o.pitchConstraintTolerance_pct}}},
            {"chosen_stream", r.chosen.stream},
            {"chosen_step", r.chosen.step},
            {"chosen_objective", r.chosen.evaluation.objective},
            {"returned_point_feasible", r.returnedFeasible},
            {"returned_point_is_chosen", r.returnedIsChosen}};
}

}  // namespace

CalibrationAcceptance judgeAcceptance(const TargetValues& calibrated, const MeasuredTargets& measured,
                                      const TargetTolerances& tolerances) {
    CalibrationAcceptance a;
    a.pk1Error_pct = errorPct(calibrated.pk1_mps2, measured.pk1_mps2);
    a.pk2Error_pct = errorPct(calibrated.pk2_mps2, measured.pk2_mps2);
    a.pitchError_pct = errorPct(calibrated.pitch_hz, measured.pitch_hz);
    a.feasible = std::fabs(a.pk2Error_pct) <= tolerances.pk2_pct && std::fabs(a.pitchError_pct) <= tolerances.pitch_pct;
    return a;
}

std::vector<std::string> calibrationWarnings(const CalibrationResult& r, const TargetTolerances& tol) {
    std::vector<std::string> warnings = r.identifiability.warnings;
    if (!r.returnedFeasible)
        warnings.push_back("the optimiser's returned point was " +
                           std::string(r.returnedKnown ? "infeasible" : "not among the evaluations") +
                           ": the best feasible evaluation kept by forkbench is reported instead");
    if (std::fabs(r.acceptance.pk1Error_pct) > tol.pk1_pct)
        warnings.push_back("pk1 misses its tolerance: the objective could not be brought within " +
                           formatNumber(tol.pk1_pct) + " %");
    for (const auto& w : r.identifiabilityUsed->warnings) warnings.push_back(w);
    return warnings;
}

nlohmann::json calibrationJson(const CalibrationResult& r, const ParameterMap& map, const CalibrationSpec& spec,
                               const MeasuredTargets& measured) {
    const std::size_t n = map.size();
    const TargetTolerances& tol = spec.tolerances;
    const TargetValues& ini = r.initial;
    const TargetValues& cal = r.calibrated;
    const ChosenPointIdentifiability& id = r.identifiability;
    return {
        {"algorithm", r.algorithm},
        {"objective", objectiveName(r.kind)},
        {"evaluations", r.evaluations},
        {"feasible", r.acceptance.feasible},
        {"problem",
         {{"targets", 3},
          {"unknowns", n},
          {"note", "The published problem (eq. 3-4) has 3 targets (pk1 as the objective, pk2 and the pitch frequency "
                   "as constraints) for " + std::to_string(n) +
                   " unknowns: it is underdetermined, and the data fix at most 3 independent parameter combinations "
                   "(see identifiability). The signal objective uses whole channels, with the same constraints."}}},
        {"parameters", parametersJson(r, map)},
        {"targets",
         {{"pk1", targetJson(measured.pk1_mps2, ini.pk1_mps2, cal.pk1_mps2, tol.pk1_pct)},
          {"pk2", targetJson(measured.pk2_mps2, ini.pk2_mps2, cal.pk2_mps2, tol.pk2_pct)},
          {"pitch_hz", targetJson(measured.pitch_hz, ini.pitch_hz, cal.pitch_hz, tol.pitch_pct)}}},
        {"signal_residual", {{"channels", spec.signal.channels},
                             {"window_s", {measured.windows.frontImpact_s + spec.signal.beginAfterFrontImpact_s,
                                           measured.windows.rearImpact_s + spec.signal.endAfterRearImpact_s}},
                             {"initial", ini.signalResidual},
                             {"calibrated", cal.signalResidual}}},
        {"optimiser", optimiserJson(r, spec)},
        {"identifiability",
         {{"at", "calibrated point, forward differences of " + formatNumber(r.finiteDifferenceStep) +
                     " in optimiser coordinates"},
          {"published", identifiabilityJson(id.publishedReport, &id.published)},
          {"signal", id.signalReport ? identifiabilityJson(*id.signalReport) : nlohmann::json(nullptr)}}},
        {"warnings", r.warnings},
        {"measured", {{"t_pk1_s", measured.t_pk1_s}, {"t_pk2_s", measured.t_pk2_s}}}};
}

void writeCalibratedVehicle(const std::string& vehicleFile, const ParameterMap& map,
                            const std::vector<double>& physical, const std::string& descriptionSuffix,
                            const CalibrationProvenance& provenance, const std::string& path) {
    nlohmann::json calibrated = readVehicleJsonInlined(vehicleFile);
    map.applyToJson(calibrated, physical);
    calibrated["description"] = calibrated.value("description", std::string()) + descriptionSuffix;
    nlohmann::json parameters = nlohmann::json::array();
    for (std::size_t i = 0; i < map.size(); ++i) {
        const BoundParameter& b = map.parameters()[i];
        parameters.push_back({{"name", b.name},
                              {"value", physical.at(i)},
                              {"lower", b.lower},
                              {"upper", b.upper},
                              {"scale", b.scale == ParameterScale::Log ? "log" : "linear"},
                              {"identified", i < provenance.identified.size() && provenance.identified[i]}});
    }
    calibrated["calibration"] = {{"by", "forkbench calibrate"},
                                 {"objective", provenance.objective},
                                 {"algorithm", provenance.algorithm},
                                 {"test", provenance.test},
                                 {"parameters", parameters}};
    writeJsonFile(path, calibrated);
    readVehicleSpec(path);  // the written file must read back
}

}  // namespace forkbench
