#include "calibration/calibration_output.h"

#include "bench/vehicle_file.h"
#include "calibration/evaluation_cache.h"
#include "common/errors.h"
#include "common/file_output.h"
#include "common/json_input.h"
#include "common/output_folder.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace forkbench {

namespace fs = std::filesystem;

std::string readCalibrationInput(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open file");
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}


OutputFolderLock prepareCalibrationOutput(const CalibrationRunOptions& o, const CalibrationSpec& spec,
                                          const std::string& specText) {
    const fs::path out(o.outFolder);
    OutputFolderLock lock(out.string(), "calibrate");
    const std::string inputs = readVehicleJsonInlined(o.vehicleFile).dump() + "\n" + specText + "\n" +
                               readCalibrationInput((fs::path(o.testFolder) / "test.json").string()) + "\n" +
                               readCalibrationInput((fs::path(o.testFolder) / "average.csv").string()) + "\n" + o.algorithm +
                               "\n" + o.objective;
    const std::string print = fingerprintText(inputs);
    const fs::path resumeFile = out / "resume.json";
    if (o.resume && fs::exists(resumeFile)) {
        const nlohmann::json r = readJsonFile(resumeFile.string());
        const std::string previous = r.value("fingerprint", std::string());
        if (previous != print)
            throw InputError(resumeFile.string() + ": fingerprint: \"" + previous +
                             "\" was written for other inputs (vehicle, spec, dataset, algorithm or objective) than "
                             "this run's \"" + print + "\": run without --resume or use another --out");
    }
    removeEarlierResults(out.string(),
                         {"calibration.json", "calibration.infeasible.json", "vehicle.calibrated.json", "timing.json"});
    writeJsonFile(resumeFile.string(), {{"fingerprint", print},
                                        {"algorithm", o.algorithm},
                                        {"objective", o.objective},
                                        {"vehicle", o.vehicleFile},
                                        {"test", o.testFolder},
                                        {"spec", o.specFile.empty() ? std::string(spec.file) : o.specFile}});
    return lock;
}

}  // namespace forkbench
