#include "diagnosis/remote_candidate_evaluation.h"

#include "calibration/remote_evaluation.h"
#include "common/byte_message.h"
#include "common/remote_work.h"
#include "diagnosis/diagnosis_inputs.h"

#include <memory>

namespace forkbench {

namespace {

/// A model as a worker builds it: the inputs it shares with the other models of the
/// diagnosis, its base parameters' map (the model refers to it), the model and the step
/// budget of its evaluations.
struct WorkerModel {
    std::shared_ptr<const DiagnosisInputs> inputs;
    ParameterMap map;
    CandidateModel model;
    long stepBudget;
    WorkerModel(std::shared_ptr<const DiagnosisInputs> in, const CalibrationSpec& spec, const nlohmann::json& recipe,
                long budget)
        : inputs(std::move(in)),
          map(spec, inputs->vehicle),
          model(inputs->vehicle, map, recipe.at("warm_start").get<std::vector<double>>(),
                recipe.at("extension").get<std::string>(), recipe.at("added_from_map").get<std::size_t>(),
                recipe.at("warm_base").get<bool>()),
          stepBudget(budget) {}
};

/// The base parameters of a recipe as a spec with absolute bounds: the same map as rank 0's.
CalibrationSpec recipeSpec(const nlohmann::json& recipe) {
    CalibrationSpec spec;
    spec.file = "the diagnosis's base parameters";
    for (const nlohmann::json& p : recipe.at("base_parameters")) {
        ParameterSpec s;
        s.name = p.at("name").get<std::string>();
        s.field = "base_parameters[" + std::to_string(spec.parameters.size()) + "]";
        s.lower = p.at("lower").get<double>();
        s.upper = p.at("upper").get<double>();
        s.scale = p.at("scale").get<std::string>() == "log" ? ParameterScale::Log : ParameterScale::Linear;
        spec.parameters.push_back(std::move(s));
    }
    return spec;
}

}  // namespace

std::optional<Evaluation> evaluateOnWorkerRank(const CandidateModel& model, const DiagnosisData& data,
                                               const std::vector<double>& physical, long stepBudget) {
    RemoteWork* remote = data.source.empty() ? nullptr : RemoteWork::active();
    if (!remote) return std::nullopt;
    const std::string context = remoteContext(
        {{"inputs", nlohmann::json::parse(data.source)}, {"model", model.recipe()}, {"step_budget", stepBudget}});
    return decodeEvaluation(remote->call(kCandidateEvaluationTask, context, ByteWriter().put(physical).release()));
}

std::string runCandidateEvaluationTask(const std::string& context, const std::string& payload) {
    static ContextCache<DiagnosisInputs> inputs;
    static ContextCache<WorkerModel> models;
    const std::shared_ptr<const WorkerModel> m = models.get(context, [&](const std::string& text) {
        const nlohmann::json fields = readRemoteContext(text);
        const nlohmann::json& source = fields.at("inputs");
        const std::shared_ptr<const DiagnosisInputs> in = inputs.get(source.dump(), [&](const std::string&) {
            DiagnosisRunOptions o;
            o.vehicleFile = source.at("vehicle").get<std::string>();
            o.testFolder = source.at("test").get<std::string>();
            o.fast = source.at("fast").get<bool>();
            o.excitation = source.at("excitation").get<std::string>();
            return std::make_shared<const DiagnosisInputs>(readDiagnosisInputs(o, [](const std::string&) {}));
        });
        const nlohmann::json& recipe = fields.at("model");
        return std::make_shared<const WorkerModel>(in, recipeSpec(recipe), recipe, fields.at("step_budget").get<long>());
    });
    ByteReader in(payload, "diagnosis evaluation task");
    return encodeEvaluation(evaluateCandidate(m->model, m->inputs->data, in.getDoubles(), m->stepBudget));
}

}  // namespace forkbench
