#include "diagnosis/screening_refinement.h"

#include <algorithm>
#include <cmath>

namespace forkbench {

namespace {

/// Whether a and b agree in every coordinate but `axis`.
bool onLine(const std::vector<double>& a, const std::vector<double>& b, std::size_t axis) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (i != axis && a[i] != b[i]) return false;
    return true;
}

/// (coordinate along the axis, objective) of the line's points, sorted, one per coordinate
/// (the lowest objective of repeats).
std::vector<std::pair<double, double>> lineProfile(const std::vector<ScreenedPoint>& points,
                                                   const std::vector<double>& through, std::size_t axis) {
    std::vector<std::pair<double, double>> profile;
    for (const ScreenedPoint& p : points)
        if (onLine(p.z, through, axis)) profile.emplace_back(p.z[axis], p.objective);
    std::sort(profile.begin(), profile.end());
    std::vector<std::pair<double, double>> distinct;
    for (const auto& q : profile)
        if (distinct.empty() || distinct.back().first != q.first) distinct.push_back(q);
    return distinct;
}

}  // namespace

std::optional<LineVertex> parabolicLineVertex(const std::vector<ScreenedPoint>& points,
                                              const std::vector<double>& through, std::size_t axis,
                                              double mustBeat, double minSpacing) {
    const std::vector<std::pair<double, double>> p = lineProfile(points, through, axis);
    if (p.size() < 3) return std::nullopt;
    std::size_t m = 0;
    for (std::size_t i = 1; i < p.size(); ++i)
        if (p[i].second < p[m].second) m = i;
    if (m == 0 || m + 1 == p.size()) return std::nullopt;  // no bracket: the valley is beyond a level
    const auto [x0, f0] = p[m - 1];
    const auto [x1, f1] = p[m];
    const auto [x2, f2] = p[m + 1];
    // Newton form: f0 + d01 (x - x0) + a (x - x0)(x - x1).
    const double d01 = (f1 - f0) / (x1 - x0), d12 = (f2 - f1) / (x2 - x1);
    const double a = (d12 - d01) / (x2 - x0);
    if (!(a > 0)) return std::nullopt;
    const double x = std::clamp(0.5 * (x0 + x1) - d01 / (2 * a), x0, x2);
    const double predicted = f0 + d01 * (x - x0) + a * (x - x0) * (x - x1);
    if (!(predicted < mustBeat)) return std::nullopt;
    for (const auto& q : p)
        if (std::abs(q.first - x) < minSpacing) return std::nullopt;
    LineVertex v;
    v.z = through;
    v.z[axis] = x;
    v.predicted = predicted;
    return v;
}

std::vector<std::pair<std::vector<double>, std::size_t>> screeningLines(const std::vector<ScreenedPoint>& points,
                                                                        const std::vector<std::size_t>& axes) {
    std::vector<std::pair<std::vector<double>, std::size_t>> lines;
    for (std::size_t axis : axes)
        for (const ScreenedPoint& p : points) {
            const bool known = std::any_of(lines.begin(), lines.end(), [&](const auto& l) {
                return l.second == axis && onLine(l.first, p.z, axis);
            });
            if (known) continue;
            const auto members =
                std::count_if(points.begin(), points.end(), [&](const ScreenedPoint& q) { return onLine(q.z, p.z, axis); });
            if (members >= 3) lines.emplace_back(p.z, axis);
        }
    return lines;
}

}  // namespace forkbench
