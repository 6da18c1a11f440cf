#include "diagnosis/diagnosis_base_parameters.h"

#include "default_base_parameters.h"  // generated from data/diagnosis/base-parameters*.json

namespace forkbench {

CalibrationSpec diagnosisBaseParameters(bool fast) {
    CalibrationSpec spec;
    spec.file = "diagnosis base parameters";
    auto add = [&](const char* text, const char* name) {
        for (ParameterSpec p : readCalibrationSpecText(text, name).parameters) {
            p.field = p.name;  // ParameterMap's messages: "diagnosis base parameters: <name>"
            spec.parameters.push_back(p);
        }
    };
    add(kDiagnosisBaseParametersJson, kDiagnosisBaseParametersName);
    if (!fast) add(kDiagnosisFullOnlyParametersJson, kDiagnosisFullOnlyParametersName);
    return spec;
}

}  // namespace forkbench
