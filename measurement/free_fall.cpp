#include "measurement/free_fall.h"

#include "common/errors.h"

#include <cmath>
#include <sstream>

namespace forkbench {

std::vector<FreeFallPlateau> findFreeFallPlateaus(const std::vector<double>& time_s,
                                                  const std::vector<double>& az_mps2,
                                                  const FreeFallOptions& options) {
    if (time_s.size() != az_mps2.size())
        throw InputError("free-fall plateaus: " + std::to_string(time_s.size()) + " times but " +
                         std::to_string(az_mps2.size()) + " values");
    if (!(options.tolerance_mps2 > 0) || !(options.minDuration_s > 0) || !(options.gravity_mps2 > 0)) {
        std::ostringstream msg;
        msg << "free-fall plateaus: gravity " << options.gravity_mps2 << " m/s^2, tolerance "
            << options.tolerance_mps2 << " m/s^2 and minimum duration " << options.minDuration_s
            << " s must be positive";
        throw InputError(msg.str());
    }
    std::vector<FreeFallPlateau> plateaus;
    if (time_s.size() < 2) return plateaus;
    const double step = time_s[1] - time_s[0];
    std::size_t k = 0;
    while (k < az_mps2.size()) {
        if (std::abs(az_mps2[k] + options.gravity_mps2) > options.tolerance_mps2) {
            ++k;
            continue;
        }
        const std::size_t first = k;
        double sum = 0;
        while (k < az_mps2.size() && std::abs(az_mps2[k] + options.gravity_mps2) <= options.tolerance_mps2)
            sum += az_mps2[k++];
        FreeFallPlateau p;
        p.begin_s = time_s[first];
        p.end_s = time_s[k - 1] + step;
        p.mean_mps2 = sum / static_cast<double>(k - first);
        // Compare sample counts, not differences of times, so a duration of exactly the
        // minimum is not lost to rounding.
        if (static_cast<double>(k - first) >= options.minDuration_s / step - 1e-9) plateaus.push_back(p);
    }
    return plateaus;
}

}  // namespace forkbench
