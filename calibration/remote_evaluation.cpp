#include "calibration/remote_evaluation.h"

#include "calibration/calibration_setup.h"
#include "common/byte_message.h"
#include "common/remote_work.h"

namespace forkbench {

std::string calibrationTaskContext(const CalibrationRunOptions& o) {
    return remoteContext(
        {{"vehicle", o.vehicleFile}, {"test", o.testFolder}, {"spec", o.specFile}, {"objective", o.objective}});
}

std::string runCalibrationEvaluationTask(const std::string& context, const std::string& payload) {
    static ContextCache<CalibrationSetup> setups;
    const std::shared_ptr<const CalibrationSetup> setup = setups.get(context, [](const std::string& text) {
        const nlohmann::json fields = readRemoteContext(text);
        CalibrationRunOptions o;
        o.vehicleFile = fields.at("vehicle").get<std::string>();
        o.testFolder = fields.at("test").get<std::string>();
        o.specFile = fields.at("spec").get<std::string>();
        o.objective = fields.at("objective").get<std::string>();
        return std::make_shared<const CalibrationSetup>(readCalibrationSetup(o));
    });
    ByteReader in(payload, "calibration evaluation task");
    return encodeEvaluation(setup->problem->evaluate(in.getDoubles()));
}

// Every field of TargetValues goes into the message: a new one must be added below.
static_assert(sizeof(TargetValues) == 5 * sizeof(double), "encodeEvaluation and decodeEvaluation miss a field");

std::string encodeEvaluation(const Evaluation& e) {
    const TargetValues& v = e.values;
    ByteWriter out;
    out.put(std::uint8_t{e.ok}).put(e.failure);
    out.put(v.pk1_mps2).put(v.pk2_mps2).put(v.pitch_hz).put(v.signalResidual).put(v.bounce_hz);
    out.put(e.objective).put(e.constraints).put(e.residuals).put(static_cast<std::int64_t>(e.steps)).put(e.wall_s);
    return out.release();
}

Evaluation decodeEvaluation(const std::string& bytes) {
    ByteReader in(bytes, "an evaluation from a worker rank");
    Evaluation e;
    e.ok = in.get<std::uint8_t>() != 0;
    e.failure = in.getString();
    TargetValues& v = e.values;
    v.pk1_mps2 = in.get<double>();
    v.pk2_mps2 = in.get<double>();
    v.pitch_hz = in.get<double>();
    v.signalResidual = in.get<double>();
    v.bounce_hz = in.get<double>();
    e.objective = in.get<double>();
    e.constraints = in.getDoubles();
    e.residuals = in.getDoubles();
    e.steps = static_cast<long>(in.get<std::int64_t>());
    e.wall_s = in.get<double>();
    if (!in.atEnd()) throw ComputationError("an evaluation from a worker rank: " + std::to_string(bytes.size()) + " bytes, more than one evaluation");
    return e;
}

}  // namespace forkbench
