// TorusMeshGenerator: the paper's 1088-node, 3072-tetrahedron O-ring. The
// counts, positive volumes, a conforming mesh (every inner triangle shared by
// exactly two tetrahedra, boundary triangles on the torus' surface) and the
// total volume against the torus' 2 pi^2 R r^2, less the polygonal section.

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>

#include <gtest/gtest.h>

#include "framework/core/BaseData.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

constexpr double R = 0.02605, r = 0.00155;

struct Mesh {
    std::vector<Vec3> points;
    std::vector<std::array<int, 4>> tets;
};

Mesh generate(const std::string& attributes) {
    auto sim = test::makeSimulation(R"(<Node name="root">
  <TorusMeshGenerator name="torus" )" +
                                    attributes + R"(/>
  <MeshTopology name="mesh" position="@torus.position" tetrahedra="@torus.tetrahedra"/>
</Node>)");
    Base* torus = test::findByPath(sim->root(), "/root/torus");
    Mesh m;
    std::istringstream p(torus->findField("position")->text()), t(torus->findField("tetrahedra")->text());
    for (Vec3 x; p >> x.x() >> x.y() >> x.z();)
        m.points.push_back(x);
    for (std::array<int, 4> e; t >> e[0] >> e[1] >> e[2] >> e[3];)
        m.tets.push_back(e);
    return m;
}

double volume(const Mesh& m, const std::array<int, 4>& t) {
    const Vec3 a = m.points[t[1]] - m.points[t[0]], b = m.points[t[2]] - m.points[t[0]],
               c = m.points[t[3]] - m.points[t[0]];
    return a.dot(b.cross(c)) / 6;
}

TEST(TorusMesh, ThePapersRingIsConformingAndPositive) {
    const Mesh m = generate(R"(radius="0.02605" crossSectionRadius="0.00155")");
    ASSERT_EQ(m.points.size(), 1088u);
    ASSERT_EQ(m.tets.size(), 3072u);

    double total = 0, smallest = 1;
    for (const auto& t : m.tets) {
        const double v = volume(m, t);
        smallest = std::min(smallest, v);
        total += v;
    }
    EXPECT_GT(smallest, 0.0);
    // The 16-gon section and 64-gon centre line hold 97.4 % of the smooth torus.
    const double smooth = 2 * std::numbers::pi * std::numbers::pi * R * r * r;
    EXPECT_NEAR(total / smooth, 0.973, 0.002);
    std::printf("volume %.6g m^3 (smooth torus %.6g m^3), smallest tetrahedron %.3g m^3\n", total, smooth, smallest);

    // Conforming: every face appears once (boundary) or twice (inside), and
    // the boundary faces, oriented away from their tetrahedron, enclose the
    // tetrahedra's volume (divergence theorem): the surface is closed.
    std::map<std::array<int, 3>, std::pair<int, std::array<int, 3>>> faces; // sorted -> count, outward order
    for (const auto& t : m.tets)
        for (int skip = 0; skip < 4; ++skip) {
            std::array<int, 3> f{}, sorted{};
            for (int k = 0, n = 0; k < 4; ++k)
                if (k != skip)
                    f[n++] = t[k];
            const Vec3 normal = (m.points[f[1]] - m.points[f[0]]).cross(m.points[f[2]] - m.points[f[0]]);
            if (normal.dot(m.points[t[skip]] - m.points[f[0]]) > 0)
                std::swap(f[1], f[2]); // the fourth vertex must be behind the face
            sorted = f;
            std::sort(sorted.begin(), sorted.end());
            auto& entry = faces[sorted];
            ++entry.first;
            entry.second = f;
        }
    int boundary = 0;
    double enclosed = 0;
    for (const auto& [sorted, entry] : faces) {
        const auto& [count, f] = entry;
        ASSERT_LE(count, 2);
        if (count == 2)
            continue;
        ++boundary;
        enclosed += m.points[f[0]].dot(m.points[f[1]].cross(m.points[f[2]])) / 6;
        // A boundary face lies on the section circles: its nodes are at r from the centre line.
        for (int i : f) {
            const Vec3& x = m.points[i];
            const double fromAxis = std::hypot(x.x(), x.y());
            EXPECT_NEAR(std::hypot(fromAxis - R, x.z()), r, 1e-12) << "node " << i;
        }
    }
    EXPECT_EQ(boundary, 2 * 64 * 16); // two triangles per outer quad
    EXPECT_NEAR(enclosed, total, 1e-12 * total);
}

TEST(TorusMesh, ParametersShapeTheMesh) {
    const Mesh m = generate(R"(radius="1" crossSectionRadius="0.2" nbSlices="8" nbCircleNodes="5" axis="0 1 0")");
    EXPECT_EQ(m.points.size(), 8u * 6);
    EXPECT_EQ(m.tets.size(), 3u * 8 * 5);
    for (const auto& t : m.tets)
        EXPECT_GT(volume(m, t), 0.0);
    for (const Vec3& x : m.points)
        EXPECT_LE(std::abs(x.y()), 0.2 + 1e-15); // the axis is y
}

TEST(TorusMesh, BadParametersAreErrors) {
    EXPECT_THROW(generate(R"(radius="0.01" crossSectionRadius="0.02")"), SceneError);
    EXPECT_THROW(generate(R"(radius="0.01")"), SceneError);
    EXPECT_THROW(generate(R"(radius="0.02" crossSectionRadius="0.001" nbCircleNodes="2")"), SceneError);
    EXPECT_THROW(generate(R"(radius="0.02" crossSectionRadius="0.001" axis="0 0 0")"), SceneError);
}

} // namespace
} // namespace flexgraph
