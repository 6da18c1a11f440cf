#pragma once
/// The screening's lines refined by successive parabolic interpolation, before the local fit.
///
/// Why: the screening (screeningDesign, diagnosis_candidate.h) tries each added parameter at
/// fixed fractions of its range, at two base starts. Where the base fit has bent its
/// parameters to make up for the missing effect (a stiffer ground contact for a progressive
/// tyre), the candidate's best screened point is the warm start, neutral: the effect "fits
/// worse" there, the local fit cannot leave it (a warm base parameter's first step is 1 %,
/// its valley about 2 % wide), and the valley of the true effect at the file's
/// base values lies between two levels. Measured on a progressive tyre of exponent 1.65
/// (fit mean square, (m/s^2)^2): warm start neutral 0.44; at the file's values, levels 1.5
/// and 1.75 give 2.23 and 0.89. A parabola through a line's lowest level and its neighbours
/// puts its vertex in that valley: 0.096 at exponent 1.658.
///
/// A line is the set of evaluated points that differ from one another only in one added
/// parameter's coordinate. A vertex is tried only where its predicted objective beats the
/// best point so far, so a line far from the best costs nothing.
#include <optional>
#include <vector>

namespace forkbench {

struct ScreenedPoint {
    std::vector<double> z;  ///< optimiser coordinates
    double objective = 0;   ///< fit mean square
};

struct LineVertex {
    std::vector<double> z;   ///< the line's point at the vertex
    double predicted = 0;    ///< the parabola's value there
};

/// The vertex of the parabola through the lowest point of the line through `through` along
/// coordinate `axis` and its two neighbours, when that lowest point is interior, the
/// parabola convex, its prediction below `mustBeat`, and the vertex not within `minSpacing`
/// (optimiser units) of a point already on the line. The vertex stays inside the bracket.
std::optional<LineVertex> parabolicLineVertex(const std::vector<ScreenedPoint>& points,
                                              const std::vector<double>& through, std::size_t axis,
                                              double mustBeat, double minSpacing);

/// The distinct lines of the screening: for each axis in `axes`, one representative point
/// per set of at least three points that agree in every other coordinate. In the order of
/// the points, so the refinement is deterministic.
std::vector<std::pair<std::vector<double>, std::size_t>> screeningLines(const std::vector<ScreenedPoint>& points,
                                                                        const std::vector<std::size_t>& axes);

}  // namespace forkbench
