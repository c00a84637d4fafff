// Obstacle geometry: the analytic cylinder against Bullet's cylinder
// (GJK/EPA) at many points near the side, the caps and the rim, inside and
// outside; Bullet's box, convex hull and triangle mesh against the exact
// distance to a box; poses.

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "components/collision/PrimitiveDistance.h"
#include "components/contact/BulletShape.h"
#include "components/contact/Obstacle.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double R = 0.025, H = 0.05; // radius, half height (m)

std::unique_ptr<Simulation> cylinderScene() {
    return test::makeSimulation(R"(
<Node name="root">
  <CylinderObstacle name="cylinder" center="0.1 -0.2 0.3" axis="1 2 2" radius="0.025" height="0.1"/>
</Node>)");
}

/// A point around the cylinder in its frame (axis e3 = (1,2,2)/3), from (rho, z, angle).
Vec3 cylinderPoint(double rho, double z, double angle) {
    const Vec3 axis = Vec3(1, 2, 2) / 3.0;
    const Vec3 e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
    return Vec3(0.1, -0.2, 0.3) + rho * (std::cos(angle) * e1 + std::sin(angle) * e2) + z * axis;
}

struct Region {
    const char* name;
    double rhoLo, rhoHi, zLo, zHi; // |z| range
    bool inside;
};

// Tolerances of Bullet's answer against the closed form: distance (m),
// normal (|n_a - n_b|, about radians) and witness point (m). Outside, GJK on
// the curved side converges to ~3e-11 m in distance but its witness only to
// ~1.3e-7 m (normals ~5e-5); inside, EPA approximates the side by a polytope:
// ~1.6e-8 m in depth, ~4e-6 m in witness, ~1.1e-3 in normal. Flat caps are
// exact to round-off. (Measured worst cases, printed by the test; the bounds
// below leave about a factor 3.)
struct Tolerance {
    double distance, normal, witness;
};
constexpr Tolerance outsideTolerance{1e-10, 2e-4, 5e-7}, insideTolerance{5e-8, 3e-3, 1.5e-5};

TEST(ObstacleGeometry, BulletCylinderMatchesAnalytic) {
    auto sim = cylinderScene();
    const auto& cylinder = test::componentAt<Obstacle>(*sim, "/cylinder");
    ASSERT_TRUE(cylinder.hasAnalytic());
    const Region regions[] = {
        {"side outside", R + 1e-5, R + 4e-3, 0, H - 1e-4, false},
        {"side inside", R - 4e-3, R - 1e-5, 0, H - 5e-3, true},
        {"cap outside", 0, R - 1e-4, H + 1e-5, H + 4e-3, false},
        {"cap inside", 0, R - 5e-3, H - 4e-3, H - 1e-5, true},
        {"rim outside", R + 1e-5, R + 4e-3, H + 1e-5, H + 4e-3, false},
        {"near rim inside", R - 3e-3, R - 1e-5, H - 3e-3, H - 1e-5, true},
    };
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0, 1);
    int compared = 0;
    for (const Region& region : regions) {
        double worstD = 0, worstN = 0, worstW = 0;
        for (int i = 0; i < 400; ++i) {
            const double rho = region.rhoLo + (region.rhoHi - region.rhoLo) * unit(rng);
            double z = region.zLo + (region.zHi - region.zLo) * unit(rng);
            if (i % 2)
                z = -z;
            // Inside, skip points nearly equidistant from the side and a cap: the closest feature is ambiguous.
            if (rho < R && std::abs(z) < H && std::abs((R - rho) - (H - std::abs(z))) < 2e-4)
                continue;
            const Vec3 p = cylinderPoint(rho, z, 2 * M_PI * unit(rng));
            SurfacePoint a, b;
            ASSERT_TRUE(cylinder.closest(p, 1.0, ShapePath::Analytic, a));
            ASSERT_TRUE(cylinder.closest(p, 1.0, ShapePath::Bullet, b)) << region.name << " at " << p.transpose();
            worstD = std::max(worstD, std::abs(a.distance - b.distance));
            worstN = std::max(worstN, (a.normal - b.normal).norm());
            worstW = std::max(worstW, (a.witness - b.witness).norm());
            ++compared;
        }
        const Tolerance& tol = region.inside ? insideTolerance : outsideTolerance;
        EXPECT_LT(worstD, tol.distance) << region.name;
        EXPECT_LT(worstN, tol.normal) << region.name;
        EXPECT_LT(worstW, tol.witness) << region.name;
        std::printf("%-16s worst |d| %.3g m, |n| %.3g, |w| %.3g m\n", region.name, worstD, worstN, worstW);
    }
    EXPECT_GT(compared, 2000);
}

TEST(ObstacleGeometry, AnalyticCylinderValues) {
    auto sim = cylinderScene();
    const auto& cylinder = test::componentAt<Obstacle>(*sim, "/cylinder");
    const Vec3 axis = Vec3(1, 2, 2) / 3.0;
    SurfacePoint s;
    // 3 mm outside the side: phi = 3 mm, curvature 1/rho across the axis.
    ASSERT_TRUE(cylinder.closest(cylinderPoint(R + 0.003, 0.01, 0.3), 1.0, ShapePath::Analytic, s));
    EXPECT_NEAR(s.distance, 0.003, 1e-15);
    EXPECT_NEAR(s.normal.dot(axis), 0, 1e-15);
    EXPECT_NEAR(s.curvature.trace(), 1.0 / (R + 0.003), 1e-9);
    // 2 mm above a cap.
    ASSERT_TRUE(cylinder.closest(cylinderPoint(0.01, H + 0.002, 1.0), 1.0, ShapePath::Analytic, s));
    EXPECT_NEAR(s.distance, 0.002, 1e-15);
    EXPECT_NEAR((s.normal - axis).norm(), 0, 1e-15);
    // Diagonally off the rim: the distance to the edge circle.
    ASSERT_TRUE(cylinder.closest(cylinderPoint(R + 0.003, -H - 0.004, 2.0), 1.0, ShapePath::Analytic, s));
    EXPECT_NEAR(s.distance, 0.005, 1e-15);
    // Far away: no answer within range.
    EXPECT_FALSE(cylinder.closest(cylinderPoint(R + 0.01, 0, 0), 0.005, ShapePath::Analytic, s));
    EXPECT_FALSE(cylinder.closest(cylinderPoint(R + 0.01, 0, 0), 0.005, ShapePath::Bullet, s));
}

// A force-only query (no curvature) gives the same distance, normal and
// witness, bit for bit, and a zero curvature.
TEST(ObstacleGeometry, QueriesWithoutCurvatureGiveTheSameAnswer) {
    auto sim = cylinderScene();
    const auto& cylinder = test::componentAt<Obstacle>(*sim, "/cylinder");
    for (const Vec3& p : {cylinderPoint(R + 0.003, 0.01, 0.3), cylinderPoint(0.01, H + 0.002, 1.0),
                          cylinderPoint(R + 0.003, -H - 0.004, 2.0), cylinderPoint(R - 0.001, 0.02, 0.7)})
        for (const ShapePath path : {ShapePath::Analytic, ShapePath::Bullet}) {
            SurfacePoint full, plain;
            ASSERT_TRUE(cylinder.closest(p, 1.0, path, full));
            ASSERT_TRUE(cylinder.closest(p, 1.0, path, plain, false));
            EXPECT_EQ(plain.distance, full.distance);
            EXPECT_EQ(plain.normal, full.normal);
            EXPECT_EQ(plain.witness, full.witness);
            EXPECT_EQ(plain.curvature, Mat3::Zero());
        }
}

/// Exact signed distance to the box |x| <= h (componentwise).
double boxDistance(const Vec3& p, const Vec3& h) {
    const Vec3 q = p.cwiseAbs() - h;
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

TEST(ObstacleGeometry, BulletBoxHullAndMeshMatchExactBox) {
    auto sim = test::makeSimulation(R"(
<Node name="root">
  <BoxObstacle name="box" center="0 0 0" halfExtents="0.3 0.2 0.1"/>
  <ConvexHullObstacle name="hull" points="-0.3 -0.2 -0.1  0.3 -0.2 -0.1  0.3 0.2 -0.1  -0.3 0.2 -0.1
                                          -0.3 -0.2 0.1  0.3 -0.2 0.1  0.3 0.2 0.1  -0.3 0.2 0.1"/>
  <MeshObstacle name="mesh" position="-0.3 -0.2 -0.1  0.3 -0.2 -0.1  0.3 0.2 -0.1  -0.3 0.2 -0.1
                                      -0.3 -0.2 0.1  0.3 -0.2 0.1  0.3 0.2 0.1  -0.3 0.2 0.1"
      triangles="0 2 1  0 3 2  4 5 6  4 6 7  0 1 5  0 5 4  1 2 6  1 6 5  2 3 7  2 7 6  3 0 4  3 4 7"/>
</Node>)");
    const Vec3 h(0.3, 0.2, 0.1);
    const char* names[] = {"/box", "/hull", "/mesh"};
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1, 1);
    for (const char* name : names) {
        const auto& obstacle = test::componentAt<Obstacle>(*sim, name);
        double worst = 0;
        int answered = 0;
        for (int i = 0; i < 2000; ++i) {
            // Points within 2 cm of the surface: pick one on the box, push it along a random direction.
            Vec3 p(u(rng) * 0.32, u(rng) * 0.22, u(rng) * 0.12);
            const double exact = boxDistance(p, h);
            if (std::abs(exact) > 0.02 || std::abs(exact) < 1e-6)
                continue;
            // Inside, avoid the box's medial planes where the closest face is ambiguous.
            const Vec3 gaps = h - p.cwiseAbs();
            if (exact < 0) {
                Vec3 sorted = gaps;
                std::sort(sorted.data(), sorted.data() + 3);
                if (sorted[1] - sorted[0] < 1e-4)
                    continue;
            }
            SurfacePoint s;
            ASSERT_TRUE(obstacle.closest(p, 0.05, ShapePath::Bullet, s)) << name << " at " << p.transpose();
            worst = std::max(worst, std::abs(s.distance - exact));
            EXPECT_NEAR((p - s.distance * s.normal - s.witness).norm(), 0, 1e-9) << name;
            ++answered;
        }
        EXPECT_GT(answered, 300) << name;
        EXPECT_LT(worst, 1e-9) << name;
        std::printf("%-6s worst distance error %.3g m over %d points\n", name, worst, answered);
    }
}

TEST(ObstacleGeometry, PoseMovesTheShape) {
    auto sim = cylinderScene();
    auto& cylinder = test::componentAt<Obstacle>(*sim, "/cylinder");
    const Vec3 p = cylinderPoint(R + 0.002, 0.01, 0.5);
    Rigid3 pose;
    pose.center = Vec3(0.01, 0.02, -0.03);
    pose.orientation = Quat(Eigen::AngleAxisd(0.7, Vec3(0, 1, 1).normalized()));
    cylinder.setPose(pose);
    const Vec3 moved = pose.orientation * p + pose.center;
    for (ShapePath path : {ShapePath::Analytic, ShapePath::Bullet}) {
        SurfacePoint s;
        ASSERT_TRUE(cylinder.closest(moved, 1.0, path, s));
        EXPECT_NEAR(s.distance, 0.002, 1e-9);
        EXPECT_NEAR((moved - s.distance * s.normal - s.witness).norm(), 0, 1e-9);
    }
}

TEST(ObstacleGeometry, ClosestPointOnTriangleRegions) {
    const Vec3 a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
    EXPECT_NEAR((collision::closestOnTriangle(Vec3(0.2, 0.2, 0.5), a, b, c).point - Vec3(0.2, 0.2, 0)).norm(), 0,
                1e-15);
    EXPECT_NEAR((collision::closestOnTriangle(Vec3(-1, -1, 0.3), a, b, c).point - a).norm(), 0, 1e-15);
    EXPECT_NEAR((collision::closestOnTriangle(Vec3(0.5, -2, 0), a, b, c).point - Vec3(0.5, 0, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((collision::closestOnTriangle(Vec3(1, 1, 0), a, b, c).point - Vec3(0.5, 0.5, 0)).norm(), 0, 1e-15);
    EXPECT_NEAR((collision::closestOnTriangle(Vec3(3, -0.5, 1), a, b, c).point - b).norm(), 0, 1e-15);
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// Points exactly on the surface (where GJK's separation vector vanishes)
// still get a finite distance and a unit normal.
TEST(ObstacleGeometry, PointsOnTheSurface) {
    auto sim = test::makeSimulation(R"(
<Node name="root">
  <BoxObstacle name="box" halfExtents="0.3 0.2 0.1"/>
  <CylinderObstacle name="cylinder" radius="0.025" height="0.1"/>
  <MeshObstacle name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
</Node>)");
    struct Case {
        const char* obstacle;
        Vec3 p;
    };
    const Case cases[] = {{"/box", Vec3(0.1, 0.05, 0.1)},       {"/box", Vec3(0.3, 0.2, 0.1)},
                          {"/cylinder", Vec3(0.01, 0, 0.05)},   {"/cylinder", Vec3(0.025, 0, 0)},
                          {"/cylinder", Vec3(0, 0.025, -0.05)}, {"/mesh", Vec3(0.2, 0.2, 0)}};
    for (const Case& c : cases) {
        const auto& obstacle = test::componentAt<Obstacle>(*sim, c.obstacle);
        for (ShapePath path : {ShapePath::Analytic, ShapePath::Bullet}) {
            if (path == ShapePath::Analytic && !obstacle.hasAnalytic())
                continue;
            SurfacePoint s;
            ASSERT_TRUE(obstacle.closest(c.p, 0.01, path, s)) << c.obstacle << " " << c.p.transpose();
            // GJK on the curved cylinder side stops ~5e-12 m short; elsewhere round-off.
            EXPECT_NEAR(s.distance, 0, 1e-10) << c.obstacle << " " << c.p.transpose();
            EXPECT_TRUE(s.normal.allFinite()) << c.obstacle << " " << c.p.transpose();
            EXPECT_NEAR(s.normal.norm(), 1, 1e-12) << c.obstacle << " " << c.p.transpose();
        }
    }
}

} // namespace
} // namespace flexgraph

namespace flexgraph {
namespace {

// A MeshObstacle can take its surface from a MeshTopology: a table top of two
// triangles, seen from above (positive) and just below (negative, one-sided).
TEST(ObstacleGeometry, MeshFromTopology) {
    auto sim = test::makeSimulation(R"(
<Node name="root">
  <MeshTopology name="top" position="-1 -1 0  1 -1 0  1 1 0  -1 1 0" triangles="0 1 2  0 2 3"/>
  <MeshObstacle name="table" topology="@top"/>
</Node>)");
    const auto& table = test::componentAt<Obstacle>(*sim, "/table");
    SurfacePoint s;
    ASSERT_TRUE(table.closest(Vec3(0.3, -0.2, 0.001), 0.002, ShapePath::Bullet, s));
    EXPECT_NEAR(s.distance, 0.001, 1e-15);
    EXPECT_NEAR((s.normal - Vec3::UnitZ()).norm(), 0, 1e-15);
    ASSERT_TRUE(table.closest(Vec3(0.3, -0.2, -0.0005), 0.002, ShapePath::Bullet, s));
    EXPECT_NEAR(s.distance, -0.0005, 1e-15);
    EXPECT_NEAR((s.normal - Vec3::UnitZ()).norm(), 0, 1e-15);
    // Beyond the range (and beyond the edge of the surface) it is not seen.
    EXPECT_FALSE(table.closest(Vec3(0.3, -0.2, -0.003), 0.002, ShapePath::Bullet, s));
    EXPECT_FALSE(table.closest(Vec3(1.01, 0, 0.0), 0.002, ShapePath::Bullet, s) && s.distance < 0);
}

} // namespace
} // namespace flexgraph
