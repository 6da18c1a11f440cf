#pragma once
/// The "-1 g" plateaus of a hub's vertical acceleration: intervals in which the wheel station
/// flies (no tyre force), so its gravity-removed z channel reads about -g (docs/data-format.md:
/// a body in free fall reads -9.81 m/s^2 on its z channel).
#include <vector>

namespace forkbench {

struct FreeFallOptions {
    double gravity_mps2 = 9.81;  ///< the g of the data format
    /// A sample belongs to a plateau while |a + g| <= tolerance. 1 m/s^2 (about 0.1 g) holds
    /// the sensor noise and the residual vibration of a flying axle, and is crossed in a few
    /// milliseconds by an oscillation that merely swings through -g.
    double tolerance_mps2 = 1.0;
    /// Shorter runs of samples are swings through -g, not flight.
    double minDuration_s = 0.03;
};

struct FreeFallPlateau {
    double begin_s = 0;  ///< first sample in the band
    double end_s = 0;    ///< last sample in the band plus one sample step
    double mean_mps2 = 0;
    double duration_s() const { return end_s - begin_s; }
};

/// Maximal runs of consecutive samples within the band lasting at least minDuration_s, in
/// time order. @throws InputError if the sizes differ or the options are not positive.
std::vector<FreeFallPlateau> findFreeFallPlateaus(const std::vector<double>& time_s,
                                                  const std::vector<double>& az_mps2,
                                                  const FreeFallOptions& options = {});

}  // namespace forkbench
