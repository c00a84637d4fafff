// The voxeliser behind SparseGridTopology: the triangle-box test against an
// independent clipping reference, the winding number, a sphere's voxel
// volume bracketing the polyhedron's and converging to 4/3 pi r^3 at first
// order in the cell size, and a torus keeping its hole.

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "components/topology/ClosedSurface.h"
#include "components/topology/SurfaceVoxelizer.h"
#include "components/topology/TriangleBoxOverlap.h"
#include "components/topology/WindingNumber.h"

namespace flexgraph {
namespace {

/// Reference for the overlap: clip the triangle by the box's six half-spaces
/// (Sutherland-Hodgman); they overlap iff something is left.
bool clippedTriangleIsNonEmpty(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& lo, const Vec3& hi) {
    std::vector<Vec3> poly = {a, b, c};
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const auto inside = [&](const Vec3& p) {
                return side == 0 ? p[axis] >= lo[axis] : p[axis] <= hi[axis];
            };
            const double bound = side == 0 ? lo[axis] : hi[axis];
            std::vector<Vec3> out;
            for (std::size_t i = 0; i < poly.size(); ++i) {
                const Vec3 &p = poly[i], &q = poly[(i + 1) % poly.size()];
                if (inside(p))
                    out.push_back(p);
                if (inside(p) != inside(q))
                    out.push_back(p + (q - p) * ((bound - p[axis]) / (q[axis] - p[axis])));
            }
            poly = std::move(out);
            if (poly.empty())
                return false;
        }
    return true;
}

TEST(TriangleBoxOverlap, AgreesWithClippingOnRandomTriangles) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    const Vec3 centre(0.1, -0.2, 0.3), half(0.5, 0.7, 0.4);
    int overlapping = 0, separatedByEdgeAxisOnly = 0;
    for (int trial = 0; trial < 200000; ++trial) {
        const Vec3 a(u(rng), u(rng), u(rng));
        const Vec3 b = a + 0.6 * Vec3(u(rng), u(rng), u(rng)), c = a + 0.6 * Vec3(u(rng), u(rng), u(rng));
        const bool expected = clippedTriangleIsNonEmpty(a, b, c, centre - half, centre + half);
        ASSERT_EQ(triangleOverlapsBox(a, b, c, centre, half), expected) << "trial " << trial;
        overlapping += expected;
        // Cases the box axes and the triangle's plane do not decide: the 9 edge axes are exercised.
        const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
        const Vec3 n = (b - a).cross(c - a);
        const double r = half.dot(n.cwiseAbs()), d = n.dot(a - centre);
        if (!expected && (lo.array() <= (centre + half).array()).all() &&
            (hi.array() >= (centre - half).array()).all() && std::abs(d) <= r)
            ++separatedByEdgeAxisOnly;
    }
    EXPECT_GT(overlapping, 1000);
    EXPECT_GT(separatedByEdgeAxisOnly, 100);
}

TEST(TriangleBoxOverlap, TouchingCountsAsOverlap) {
    const Vec3 centre(0.5, 0.5, 0.5), half(0.5, 0.5, 0.5);
    // In the face x = 1, touching along an edge, at a corner only, and just off.
    EXPECT_TRUE(triangleOverlapsBox({1, 0.2, 0.2}, {1, 0.8, 0.2}, {1, 0.5, 0.8}, centre, half));
    EXPECT_TRUE(triangleOverlapsBox({1, 1, 0}, {1, 1, 1}, {2, 2, 0.5}, centre, half));
    EXPECT_TRUE(triangleOverlapsBox({1, 1, 1}, {2, 1, 1}, {1, 2, 1.5}, centre, half));
    EXPECT_FALSE(triangleOverlapsBox({1.001, 0.2, 0.2}, {1.001, 0.8, 0.2}, {1.001, 0.5, 0.8}, centre, half));
}

/// The unit cube [0,1]^3, outward: the same 12 triangles as tests/data/meshes/closed_cube.obj.
ClosedSurface unitCube() {
    return makeClosedSurface({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}},
                             {{0, 3, 2},
                              {0, 2, 1},
                              {4, 5, 6},
                              {4, 6, 7},
                              {0, 1, 5},
                              {0, 5, 4},
                              {3, 7, 6},
                              {3, 6, 2},
                              {0, 4, 7},
                              {0, 7, 3},
                              {1, 2, 6},
                              {1, 6, 5}},
                             {}, "cube");
}

TEST(WindingNumber, IsOneInsideZeroOutsideAndFlipsWithOrientation) {
    ClosedSurface cube = unitCube();
    EXPECT_NEAR(windingNumber(cube.points, cube.triangles, {0.5, 0.5, 0.5}), 1.0, 1e-12);
    EXPECT_NEAR(windingNumber(cube.points, cube.triangles, {0.01, 0.99, 0.02}), 1.0, 1e-9);
    EXPECT_NEAR(windingNumber(cube.points, cube.triangles, {1.5, 0.5, 0.5}), 0.0, 1e-12);
    EXPECT_NEAR(windingNumber(cube.points, cube.triangles, {-3, 7, 2}), 0.0, 1e-12);
    for (Triangle& t : cube.triangles)
        std::swap(t[1], t[2]);
    EXPECT_NEAR(windingNumber(cube.points, cube.triangles, {0.5, 0.5, 0.5}), -1.0, 1e-12);
}

/// An icosahedron subdivided `levels` times, its vertices on the sphere of
/// radius r about the origin, outward.
ClosedSurface icosphere(int levels, double r) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                           {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    std::vector<Triangle> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                               {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                               {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (Vec3& x : p)
        x.normalize();
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<Index, Index>, Index> middle;
        const auto mid = [&](Index a, Index b) {
            const auto key = std::minmax(a, b);
            auto [it, added] = middle.emplace(key, Index(p.size()));
            if (added)
                p.push_back((p[a] + p[b]).normalized());
            return it->second;
        };
        std::vector<Triangle> finer;
        for (const Triangle& tri : f) {
            const Index ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
            finer.insert(finer.end(), {{tri[0], ab, ca}, {tri[1], bc, ab}, {tri[2], ca, bc}, {ab, bc, ca}});
        }
        f = std::move(finer);
    }
    for (Vec3& x : p)
        x *= r;
    return makeClosedSurface(std::move(p), f, {}, "icosphere");
}

double enclosedVolume(const ClosedSurface& s) { // the divergence theorem
    double v = 0;
    for (const Triangle& t : s.triangles)
        v += s.points[t[0]].dot(s.points[t[1]].cross(s.points[t[2]])) / 6;
    return v;
}

struct Volumes {
    double inside, insideAndBoundary;
};

Volumes voxelVolumes(const ClosedSurface& s, Index nodes, double halfWidth) {
    GridBox grid{{nodes, nodes, nodes}, Vec3::Constant(-halfWidth), Vec3::Constant(halfWidth)};
    const std::vector<CellKind> kinds = voxelizeClosedSurface(grid, s);
    const double cell = grid.spacing().prod();
    Volumes v{0, 0};
    for (CellKind k : kinds) {
        v.inside += k == CellKind::Inside ? cell : 0;
        v.insideAndBoundary += k != CellKind::Outside ? cell : 0;
    }
    return v;
}

TEST(SurfaceVoxelizer, SphereVolumeIsBracketedAndConvergesAtFirstOrder) {
    const double r = 1.0, exact = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const ClosedSurface sphere = icosphere(5, r); // 20480 triangles
    const double polyhedron = enclosedVolume(sphere);
    EXPECT_NEAR(polyhedron / exact, 1.0, 2e-3);
    std::vector<double> h, under, over;
    for (Index cells : {8u, 16u, 32u, 64u}) {
        const Volumes v = voxelVolumes(sphere, cells + 1, 1.1 * r);
        // Inside cells lie within the polyhedron; with the boundary cells they cover it.
        EXPECT_LT(v.inside, polyhedron);
        EXPECT_GT(v.insideAndBoundary, polyhedron);
        h.push_back(2.2 * r / cells);
        under.push_back(exact - v.inside);
        over.push_back(v.insideAndBoundary - exact);
        std::printf("cells %2u h %.4f  inside %.5f (error %.5f)  inside+boundary %.5f (error %.5f)  exact %.5f\n",
                    cells, h.back(), v.inside, under.back(), v.insideAndBoundary, over.back(), exact);
    }
    for (std::size_t k = 1; k < h.size(); ++k) {
        const double rateUnder = std::log2(under[k - 1] / under[k]), rateOver = std::log2(over[k - 1] / over[k]);
        std::printf("h %.4f -> %.4f: rate inside %.3f, inside+boundary %.3f\n", h[k - 1], h[k], rateUnder, rateOver);
        // Both errors are a shell of cells along the surface: O(area x h).
        EXPECT_GT(rateUnder, 0.7);
        EXPECT_LT(rateUnder, 1.4);
        EXPECT_GT(rateOver, 0.7);
        EXPECT_LT(rateOver, 1.4); // 1.30 measured at the coarsest pair, before the asymptotic range
    }
    EXPECT_LT(under.back() / exact, 0.09); // measured 0.076 and 0.079 at 64 cells
    EXPECT_LT(over.back() / exact, 0.09);
}

/// A torus about the z axis (tube centre radius R, tube radius a), outward.
ClosedSurface torus(double R, double a, Index around, Index tube) {
    std::vector<Vec3> p;
    for (Index i = 0; i < around; ++i)
        for (Index j = 0; j < tube; ++j) {
            const double u = 2 * std::numbers::pi * i / around, v = 2 * std::numbers::pi * j / tube;
            p.emplace_back((R + a * std::cos(v)) * std::cos(u), (R + a * std::cos(v)) * std::sin(u), a * std::sin(v));
        }
    std::vector<Quad> quads;
    for (Index i = 0; i < around; ++i)
        for (Index j = 0; j < tube; ++j) {
            const Index i1 = (i + 1) % around, j1 = (j + 1) % tube;
            quads.push_back({i * tube + j, i1 * tube + j, i1 * tube + j1, i * tube + j1});
        }
    return makeClosedSurface(std::move(p), {}, quads, "torus");
}

TEST(SurfaceVoxelizer, TorusKeepsItsHole) {
    const ClosedSurface ring = torus(1.0, 0.35, 64, 32);
    // Outward orientation: the winding number is +1 in the tube.
    EXPECT_NEAR(windingNumber(ring.points, ring.triangles, {1, 0, 0}), 1.0, 1e-9);
    EXPECT_NEAR(windingNumber(ring.points, ring.triangles, {0, 0, 0}), 0.0, 1e-9);
    const GridBox grid{{31, 31, 11}, {-1.5, -1.5, -0.5}, {1.5, 1.5, 0.5}}; // 0.1 m cells
    const std::vector<CellKind> kinds = voxelizeClosedSurface(grid, ring);
    int inside = 0, boundary = 0;
    for (CellKind k : kinds) {
        inside += k == CellKind::Inside;
        boundary += k == CellKind::Boundary;
    }
    EXPECT_GT(inside, 0);
    EXPECT_GT(boundary, 0);
    // The hole: the cells of the square |x|, |y| < 0.4 m (corners 0.57 m from the axis; the tube's inner rim is at
    // 0.65 m) are outside on every layer.
    for (Index z = 0; z < 10; ++z)
        for (Index y = 11; y < 19; ++y)
            for (Index x = 11; x < 19; ++x)
                EXPECT_EQ(kinds[grid.cell(x, y, z)], CellKind::Outside) << x << " " << y << " " << z;
    // The tube's core circle is inside, all the way round: the cells holding (cos u, sin u, 0) on the mid layers.
    for (int step = 0; step < 32; ++step) {
        const double u = 2 * std::numbers::pi * step / 32;
        const Index x = Index((std::cos(u) + 1.5) / 0.1), y = Index((std::sin(u) + 1.5) / 0.1);
        for (Index z : {4u, 5u})
            EXPECT_EQ(kinds[grid.cell(x, y, z)], CellKind::Inside) << "u " << u << " z " << z;
    }
}

TEST(SurfaceVoxelizer, IsDeterministic) {
    const ClosedSurface sphere = icosphere(3, 0.7);
    const GridBox grid{{13, 11, 9}, {-0.8, -0.75, -0.9}, {0.85, 0.8, 0.75}};
    EXPECT_EQ(voxelizeClosedSurface(grid, sphere), voxelizeClosedSurface(grid, sphere));
}

} // namespace
} // namespace flexgraph
