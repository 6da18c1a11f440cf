// The screening's parabolic refinement on hand-made profiles: a parabola's vertex is found
// exactly, an asymmetric valley is narrowed pass by pass, and no point is proposed where the
// lowest level is at an end, where the prediction cannot beat the best so far, or on top of
// a point already tried.
#include "diagnosis/screening_refinement.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

using namespace forkbench;

namespace {

/// Points along coordinate 1 of (base0, z, base2) at the given levels.
std::vector<ScreenedPoint> line(const std::vector<double>& levels, const std::function<double(double)>& f,
                                double base0 = 0.5, double base2 = -2.0) {
    std::vector<ScreenedPoint> points;
    for (double z : levels) points.push_back({{base0, z, base2}, f(z)});
    return points;
}

}  // namespace

TEST(ScreeningRefinement, TheVertexOfAParabolaIsFoundInOneStep) {
    const auto f = [](double z) { return 1.0 + 4.0 * (z - 0.3) * (z - 0.3); };
    const auto points = line({-1.0, 0.0, 1.0, 2.0}, f);
    const auto v = parabolicLineVertex(points, points[0].z, 1, 1e9, 1e-3);
    ASSERT_TRUE(v);
    EXPECT_NEAR(v->z[1], 0.3, 1e-12);
    EXPECT_NEAR(v->predicted, 1.0, 1e-12);
    EXPECT_EQ(v->z[0], 0.5);  // the other coordinates are the line's
    EXPECT_EQ(v->z[2], -2.0);
}

TEST(ScreeningRefinement, SuccessiveVerticesNarrowAnAsymmetricValley) {
    // exp(3u) - 3u, u = z - 0.37: minimum 1 at z = 0.37, steep on one side.
    const auto f = [](double z) { return std::exp(3 * (z - 0.37)) - 3 * (z - 0.37); };
    auto points = line({-1.0, -0.5, 0.0, 0.5, 1.0, 1.5}, f);
    double error = std::abs(0.5 - 0.37);  // the best level's
    for (int pass = 0; pass < 2; ++pass) {
        const auto v = parabolicLineVertex(points, points[0].z, 1, 1e9, 1e-6);
        ASSERT_TRUE(v) << "pass " << pass;
        const double e = std::abs(v->z[1] - 0.37);
        EXPECT_LT(e, error) << "pass " << pass;
        error = e;
        points.push_back({v->z, f(v->z[1])});
    }
    EXPECT_LT(error, 0.02);
}

TEST(ScreeningRefinement, NoVertexWithoutABracketABetterPredictionOrRoom) {
    const auto falling = [](double z) { return 5.0 - z; };
    auto points = line({0.0, 1.0, 2.0}, falling);
    EXPECT_FALSE(parabolicLineVertex(points, points[0].z, 1, 1e9, 1e-3));  // lowest at the end
    const auto bowl = [](double z) { return 1.0 + (z - 0.9) * (z - 0.9); };
    points = line({0.0, 1.0, 2.0}, bowl);
    EXPECT_FALSE(parabolicLineVertex(points, points[0].z, 1, 0.99, 1e-3));  // predicts 1, must beat 0.99
    EXPECT_TRUE(parabolicLineVertex(points, points[0].z, 1, 1.02, 1e-3));
    EXPECT_FALSE(parabolicLineVertex(points, points[0].z, 1, 1.02, 0.2));  // 0.9 is within 0.2 of 1.0
    const auto ridge = [](double z) { return 1.0 - (z - 1.0) * (z - 1.0); };
    points = line({0.0, 1.0, 2.0}, ridge);
    EXPECT_FALSE(parabolicLineVertex(points, points[0].z, 1, 1e9, 1e-3));  // concave: no minimum
}

TEST(ScreeningRefinement, LinesAreThePointsThatDifferInOneCoordinateOnly) {
    const auto f = [](double z) { return (z - 0.2) * (z - 0.2); };
    std::vector<ScreenedPoint> points = line({-1, 0, 1}, f);   // a line along 1 at (0.5, ., -2)
    for (const auto& p : line({-1, 0, 1}, f, 0.7)) points.push_back(p);  // another at (0.7, ., -2)
    for (const auto& p : line({-1, 0}, f, 0.9)) points.push_back(p);     // two points: no line
    const auto lines = screeningLines(points, {1});
    ASSERT_EQ(lines.size(), 2u);
    EXPECT_EQ(lines[0].first[0], 0.5);
    EXPECT_EQ(lines[1].first[0], 0.7);
    // Along coordinate 0 the points (0.5|0.7|0.9, -1, -2) form a line, and so do those at z1 = 0.
    const auto across = screeningLines(points, {0});
    EXPECT_EQ(across.size(), 2u);
    // The vertex of one line ignores the points of another.
    const auto v = parabolicLineVertex(points, lines[1].first, 1, 1e9, 1e-3);
    ASSERT_TRUE(v);
    EXPECT_NEAR(v->z[1], 0.2, 1e-12);
    EXPECT_EQ(v->z[0], 0.7);
}
