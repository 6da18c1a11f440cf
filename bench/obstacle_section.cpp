#include "bench/obstacle_section.h"

#include "common/errors.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace forkbench {

namespace {

struct Segment {
    Point2 a, b;  ///< a.x <= b.x
};

/// The cut of one triangle by the plane y = y0: a segment, or nothing.
bool cutTriangle(const Vec3d& p, const Vec3d& q, const Vec3d& r, double y0, Segment& out) {
    std::vector<Point2> points;
    const Vec3d* v[3] = {&p, &q, &r};
    for (int i = 0; i < 3; ++i) {
        const Vec3d& s = *v[i];
        const Vec3d& t = *v[(i + 1) % 3];
        const double ds = s[1] - y0, dt = t[1] - y0;
        if (ds == 0) points.push_back({s[0], s[2]});
        if ((ds < 0 && dt > 0) || (ds > 0 && dt < 0)) {
            const double f = ds / (ds - dt);
            points.push_back({s[0] + f * (t[0] - s[0]), s[2] + f * (t[2] - s[2])});
        }
    }
    if (points.size() < 2) return false;
    auto [lo, hi] = std::minmax_element(points.begin(), points.end(), [](const Point2& m, const Point2& n) { return m.x < n.x; });
    out = {*lo, *hi};
    return true;
}

/// Highest z of the cut at x (segments covering x), -inf if none.
double envelopeAt(const std::vector<Segment>& segments, double x) {
    double z = -INFINITY;
    for (const Segment& s : segments) {
        if (x < s.a.x - 1e-12 || x > s.b.x + 1e-12) continue;
        const double dx = s.b.x - s.a.x;
        z = std::max(z, dx > 1e-12 ? s.a.z + (x - s.a.x) / dx * (s.b.z - s.a.z) : std::max(s.a.z, s.b.z));
    }
    return z;
}

}  // namespace

std::vector<Point2> calcUpperSection(const TriangleMesh& mesh, double y0) {
    std::vector<Segment> segments;
    for (const auto& t : mesh.triangles) {
        Segment s;
        if (cutTriangle(mesh.vertices_m[t[0]], mesh.vertices_m[t[1]], mesh.vertices_m[t[2]], y0, s)) segments.push_back(s);
    }
    // The envelope of straight segments is straight between their end points (they meet only
    // at shared end points on a closed surface), so those x values are its vertices.
    std::vector<double> xs;
    for (const Segment& s : segments) {
        xs.push_back(s.a.x);
        xs.push_back(s.b.x);
    }
    std::sort(xs.begin(), xs.end());
    xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }), xs.end());
    std::vector<Point2> out;
    for (double x : xs) {
        const double z = envelopeAt(segments, x);
        // Drop vertices in the middle of a straight run: an edge-on triangle fan adds many.
        if (out.size() >= 2) {
            const Point2& a = out[out.size() - 2];
            const Point2& b = out.back();
            const double cross = (b.x - a.x) * (z - a.z) - (b.z - a.z) * (x - a.x);
            if (std::abs(cross) < 1e-12) out.pop_back();
        }
        out.push_back({x, z});
    }
    return out;
}

namespace {

/// A measured section's points, from the leading bottom edge.
std::vector<Point2> measuredSection(const ObstacleDefinition& o) {
    std::vector<Point2> section;
    for (std::size_t i = 0; i < o.section_x_m.size(); ++i) section.push_back({o.section_x_m[i], o.section_z_m[i]});
    return section;
}

/// The upper section of the obstacle's mesh at mid-width, from its leading bottom edge,
/// starting and ending on the ground. @throws InputError when it is no obstacle on the
/// ground of the declared height.
std::vector<Point2> meshSection(const ObstacleDefinition& o) {
    const TriangleMesh mesh = readTriangleMesh(o.mesh_file, getMeshUnitScale(o.mesh_unit));
    double yMin = INFINITY, yMax = -INFINITY, zMin = INFINITY;
    for (const Vec3d& v : mesh.vertices_m) {
        yMin = std::min(yMin, v[1]);
        yMax = std::max(yMax, v[1]);
        zMin = std::min(zMin, v[2]);
    }
    std::vector<Point2> section = calcUpperSection(mesh, 0.5 * (yMin + yMax));
    if (section.size() < 2)
        throw InputError(o.mesh_file + ": the obstacle mesh has no section at mid-width");
    if (std::abs(zMin) > 1e-3) {
        std::ostringstream msg;
        msg << o.mesh_file << ": the obstacle mesh's lowest point is at z = " << zMin
            << " m (expected the obstacle to stand on the ground, z = 0, within 1 mm)";
        throw InputError(msg.str());
    }
    const double x0Mesh = section.front().x;
    double top = 0;
    for (Point2& p : section) {
        p.x -= x0Mesh;
        p.z = std::max(0.0, p.z);
        top = std::max(top, p.z);
    }
    // Start and end on the ground (a mesh's vertical faces give the bottom corners).
    if (section.front().z > 0) section.insert(section.begin(), {0.0, 0.0});
    if (section.back().z > 0) section.push_back({section.back().x, 0.0});
    if (std::abs(top - o.height_m) > 1e-3) {
        std::ostringstream msg;
        msg << o.mesh_file << ": the section's highest point is " << top << " m but test.json declares obstacle.height_m "
            << o.height_m << " m (expected them to agree within 1 mm: is mesh_unit right?)";
        throw InputError(msg.str());
    }
    return section;
}

}  // namespace

ObstacleProfile makeObstacleProfile(const ObstacleDefinition& o, double x0) {
    std::vector<Point2> section;
    switch (o.shape) {
    case ObstacleShape::Trapezoid: return ObstacleProfile::trapezoid(o, x0);
    case ObstacleShape::Profile: section = measuredSection(o); break;
    case ObstacleShape::Mesh: section = meshSection(o); break;
    }
    for (Point2& p : section) p.x += x0;
    return ObstacleProfile(section);
}

}  // namespace forkbench
