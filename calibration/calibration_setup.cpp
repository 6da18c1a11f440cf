#include "calibration/calibration_setup.h"

#include "calibration/calibration_output.h"
#include "calibration/parameter_map.h"
#include "calibration/record_objective.h"

namespace forkbench {

CalibrationSetup readCalibrationSetup(const CalibrationRunOptions& o) {
    CalibrationSetup s;
    s.kind = parseObjectiveKind(o.objective);
    const bool record = s.kind == ObjectiveKind::Record;
    s.vehicle = readVehicleSpec(o.vehicleFile);
    s.dataset = readMeasuredDataset(o.testFolder);
    if (o.specFile.empty()) {
        s.spec = record ? readDefaultRecordCalibrationSpec() : readDefaultCalibrationSpec();
        s.specText = record ? defaultRecordCalibrationSpecText() : defaultCalibrationSpecText();
    } else {
        s.spec = readCalibrationSpec(o.specFile);
        s.specText = readCalibrationInput(o.specFile);
    }
    appendVehicleUnknowns(s.spec, o.vehicleFile);
    const ParameterMap map(s.spec, s.vehicle);
    s.measured = calcMeasuredTargets(s.dataset, s.vehicle.wheelbase_m());
    s.problem = std::make_unique<CalibrationProblem>(s.vehicle, s.dataset.test, s.measured, map, s.spec, s.kind);
    if (record) {
        s.split = splitRunsOddEven(s.dataset, s.measured.windows, "the record objective");
        s.targets = std::make_shared<const RecordTargets>(
            makeRecordTargets(s.dataset, *s.split, s.vehicle.wheelbase_m(), s.spec.record));
        s.problem->setRecordTargets(s.targets);
    }
    return s;
}

}  // namespace forkbench
