#include "diagnosis/diagnosis_inputs.h"

#include "diagnosis/diagnosis_settings.h"
#include "bench/vehicle_file.h"
#include "common/errors.h"
#include "common/named_choice.h"
#include "measurement/measured_dataset.h"

#include <algorithm>

namespace forkbench {

namespace {
constexpr const DiagnosisSettings& kS = kDiagnosisSettings;
}  // namespace

DiagnosisInputs readDiagnosisInputs(const DiagnosisRunOptions& o, const std::function<void(const std::string&)>& say) {
    std::optional<Excitation> excitation;
    if (!o.excitation.empty()) {
        excitation = findNamed(o.excitation, {Excitation::Contact, Excitation::Imposed});
        if (!excitation) throw InputError("--excitation: \"" + o.excitation + "\" (expected contact or imposed)");
    }
    VehicleSpec vehicle = readVehicleSpec(o.vehicleFile);
    vehicle.solver.accuracy = std::min(vehicle.solver.accuracy, kS.evaluationAccuracy);
    nlohmann::json vehicleJson = readVehicleJsonInlined(o.vehicleFile);
    if (excitation) {
        vehicle.excitation = *excitation;
        vehicleJson["excitation"] = o.excitation;
    }
    const MeasuredDataset dataset = readMeasuredDataset(o.testFolder);
    DiagnosisData data = makeDiagnosisData(dataset, vehicle.wheelbase_m(), o.fast ? kS.fastRecord_s : 0.0,
                                           kS.windowEndAfterRear_s);
    std::optional<SignalFeatures> measured;
    try {
        measured = extractFeatures(data.average, data.test, vehicle.wheelbase_m());
    } catch (const ComputationError& e) {
        say(std::string("measured pitch not identified (") + e.what() + "): pitch left out of the targets");
    }
    std::optional<VehicleCalibrationRecord> calibration = readVehicleCalibrationRecord(vehicleJson, o.vehicleFile);
    data.source = nlohmann::json{
        {"vehicle", o.vehicleFile}, {"test", o.testFolder}, {"fast", o.fast}, {"excitation", o.excitation}}.dump();
    return {std::move(vehicle), std::move(vehicleJson), std::move(data), std::move(measured), std::move(calibration)};
}

}  // namespace forkbench
