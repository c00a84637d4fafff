#include "framework/render/Primitives.h"

#include <cmath>
#include <numbers>

namespace flexgraph {

namespace {

constexpr double twoPi = 2 * std::numbers::pi;

/// A unit vector perpendicular to the unit vector a.
Vec3 anyPerpendicular(const Vec3& a) {
    const Vec3 helper = std::abs(a.x()) < 0.9 ? Vec3(Vec3::UnitX()) : Vec3(Vec3::UnitY());
    return a.cross(helper).normalized();
}

void appendDisk(SurfaceMesh& mesh, const Vec3& c, const Vec3& normal, const Vec3& u, const Vec3& v, double r,
                RenderColor color, int segments) {
    const std::uint32_t centre = mesh.addVertex(c, normal, color);
    std::vector<std::uint32_t> rim;
    for (int k = 0; k < segments; ++k) {
        const double a = twoPi * k / segments;
        rim.push_back(mesh.addVertex(c + r * (std::cos(a) * u + std::sin(a) * v), normal, color));
    }
    for (int k = 0; k < segments; ++k) {
        const std::uint32_t p = rim[k], q = rim[(k + 1) % segments];
        // Counter-clockwise seen from the side the normal points to.
        if (u.cross(v).dot(normal) > 0)
            mesh.addTriangle(centre, p, q);
        else
            mesh.addTriangle(centre, q, p);
    }
}

} // namespace

void appendSphere(SurfaceMesh& mesh, const Vec3& c, double r, RenderColor color, int segments) {
    const int rings = segments / 2;
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int i = 0; i <= rings; ++i) {
        const double theta = std::numbers::pi * i / rings;
        for (int k = 0; k <= segments; ++k) {
            const double phi = twoPi * k / segments;
            const Vec3 n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            mesh.addVertex(c + r * n, n, color);
        }
    }
    const auto row = static_cast<std::uint32_t>(segments + 1);
    for (int i = 0; i < rings; ++i)
        for (int k = 0; k < segments; ++k) {
            const std::uint32_t a = first + i * row + k, b = a + row;
            mesh.addTriangle(a, b, b + 1);
            mesh.addTriangle(a, b + 1, a + 1);
        }
}

void appendCylinder(SurfaceMesh& mesh, const Vec3& a, const Vec3& b, double r, RenderColor color, int segments,
                    bool caps) {
    const Vec3 axis = b - a;
    if (axis.norm() <= 0)
        return;
    const Vec3 w = axis.normalized(), u = anyPerpendicular(w), v = w.cross(u);
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (int k = 0; k <= segments; ++k) {
        const double t = twoPi * k / segments;
        const Vec3 n = std::cos(t) * u + std::sin(t) * v;
        mesh.addVertex(a + r * n, n, color);
        mesh.addVertex(b + r * n, n, color);
    }
    for (int k = 0; k < segments; ++k) {
        const std::uint32_t p = first + 2 * k;
        mesh.addTriangle(p, p + 2, p + 3);
        mesh.addTriangle(p, p + 3, p + 1);
    }
    if (caps) {
        appendDisk(mesh, a, -w, u, v, r, color, segments);
        appendDisk(mesh, b, w, u, v, r, color, segments);
    }
}

void appendBox(SurfaceMesh& mesh, const Vec3& c, const Mat3& rotation, const Vec3& h, RenderColor color) {
    for (int axis = 0; axis < 3; ++axis)
        for (int side = -1; side <= 1; side += 2) {
            const int i = (axis + 1) % 3, j = (axis + 2) % 3;
            const Vec3 n = side * rotation.col(axis);
            const Vec3 centre = c + side * h[axis] * rotation.col(axis);
            const Vec3 du = h[i] * rotation.col(i), dv = h[j] * rotation.col(j);
            // (du x dv) is along +axis: keep the winding counter-clockwise seen from outside.
            const Vec3 s = side > 0 ? dv : -dv;
            const std::uint32_t p0 = mesh.addVertex(centre - du - s, n, color);
            const std::uint32_t p1 = mesh.addVertex(centre + du - s, n, color);
            const std::uint32_t p2 = mesh.addVertex(centre + du + s, n, color);
            const std::uint32_t p3 = mesh.addVertex(centre - du + s, n, color);
            mesh.addTriangle(p0, p1, p2);
            mesh.addTriangle(p0, p2, p3);
        }
}

void appendTube(SurfaceMesh& mesh, const std::vector<Vec3>& centres, const std::vector<Vec3>& sectionAxes,
                const TubeStyle& style) {
    const std::size_t n = centres.size();
    if (n < 2 || sectionAxes.size() != n)
        return;
    const int m = style.segments;
    const auto first = static_cast<std::uint32_t>(mesh.positions.size());
    for (std::size_t i = 0; i < n; ++i) {
        // Tangent by central differences (one-sided at open ends).
        const std::size_t prev = i > 0 ? i - 1 : (style.closed ? n - 1 : 0);
        const std::size_t next = i + 1 < n ? i + 1 : (style.closed ? 0 : n - 1);
        const Vec3 t = (centres[next] - centres[prev]).normalized();
        Vec3 u = sectionAxes[i] - sectionAxes[i].dot(t) * t;
        u = u.norm() > 1e-9 ? u.normalized() : anyPerpendicular(t);
        const Vec3 v = t.cross(u);
        for (int k = 0; k < m; ++k) {
            const double a = twoPi * k / m;
            const Vec3 d = std::cos(a) * u + std::sin(a) * v;
            const double fromAxis = std::min(a, twoPi - a);
            const bool stripe = style.stripeWidth > 0 && fromAxis <= style.stripeWidth;
            const RenderColor base = style.nodeColors.size() == n ? style.nodeColors[i] : style.color;
            mesh.addVertex(centres[i] + style.radius * d, d, stripe ? style.stripe : base);
        }
    }
    const std::size_t segmentsAlong = style.closed ? n : n - 1;
    for (std::size_t i = 0; i < segmentsAlong; ++i) {
        const auto r0 = first + static_cast<std::uint32_t>(i * m);
        const auto r1 = first + static_cast<std::uint32_t>(((i + 1) % n) * m);
        for (int k = 0; k < m; ++k) {
            const std::uint32_t k1 = (k + 1) % m;
            // Sections go counter-clockwise about the tangent: this winding faces outward.
            mesh.addTriangle(r0 + k, r0 + k1, r1 + k1);
            mesh.addTriangle(r0 + k, r1 + k1, r1 + k);
        }
    }
    if (!style.closed) {
        const Vec3 t0 = (centres[1] - centres[0]).normalized(), t1 = (centres[n - 1] - centres[n - 2]).normalized();
        const Vec3 u0 = anyPerpendicular(t0), u1 = anyPerpendicular(t1);
        const bool mapped = style.nodeColors.size() == n;
        appendDisk(mesh, centres[0], -t0, u0, t0.cross(u0), style.radius, mapped ? style.nodeColors[0] : style.color,
                   m);
        appendDisk(mesh, centres[n - 1], t1, u1, t1.cross(u1), style.radius,
                   mapped ? style.nodeColors[n - 1] : style.color, m);
    }
}

} // namespace flexgraph
