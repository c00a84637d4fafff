// A thick-walled sphere under internal pressure (Lame's solution), an octant
// of it on its three symmetry planes, meshed with linear tetrahedra
// (TetrahedronHyperelasticityFEMForceField, NeoHookean from E and nu) and
// inflated by SurfacePressureForceField on the cavity wall, an open surface
// closed by cones from the centre (coneApex 0 0 0): its boundary slides in the
// symmetry planes, where that energy is exact.
//
// Lame (linear elasticity): u(r) = A r + B / r^2 with
//   A = p a^3 (1 - 2 nu) / (E (b^3 - a^3)),  B = p a^3 b^3 (1 + nu) / (2 E (b^3 - a^3)).
// At p / E = 1e-4 the NeoHookean model is linear to about that relative
// order; what remains is the discretisation error of linear tetrahedra on a
// faceted sphere, which must fall as the mesh is refined.
//
// The mesh: the triangle x + y + z = 1 of the octant, cut into n^2 triangles
// and projected radially onto spheres of radius a .. b (m layers); each prism
// between two layers splits into three tetrahedra, the diagonal of each side
// face joining the lower-numbered corner's bottom to the other's top, so that
// neighbouring prisms agree.

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

constexpr double a = 1.0, b = 2.0, youngModulus = 1e6, poisson = 0.3, pressure = 100;

struct ShellOctant {
    int n, layers;
    std::vector<Vec3> points;
    std::vector<std::array<int, 4>> tetrahedra;
    std::vector<std::array<int, 3>> cavity;  ///< the wall r = a, normals away from the centre
    std::vector<std::array<int, 3>> lattice; ///< (i, j, n - i - j) of each point of a layer

    int perLayer() const { return static_cast<int>(lattice.size()); }
};

ShellOctant shellOctant(int n, int layers) {
    ShellOctant s{n, layers, {}, {}, {}, {}};
    std::vector<std::vector<int>> index(n + 1, std::vector<int>(n + 1, -1));
    for (int i = 0; i <= n; ++i)
        for (int j = 0; i + j <= n; ++j) {
            index[i][j] = static_cast<int>(s.lattice.size());
            s.lattice.push_back({i, j, n - i - j});
        }
    for (int k = 0; k <= layers; ++k) {
        const double r = a + (b - a) * k / layers;
        for (const auto& l : s.lattice)
            s.points.push_back(r * Vec3(l[0], l[1], l[2]).normalized());
    }
    std::vector<std::array<int, 3>> cells;
    for (int i = 0; i < n; ++i)
        for (int j = 0; i + j < n; ++j) {
            cells.push_back({index[i][j], index[i + 1][j], index[i][j + 1]});
            if (i + j + 2 <= n)
                cells.push_back({index[i + 1][j], index[i + 1][j + 1], index[i][j + 1]});
        }
    const int P = s.perLayer();
    for (auto c : cells) {
        std::sort(c.begin(), c.end()); // p < q < r: the side diagonals run from the lower bottom to the higher top
        for (int k = 0; k < layers; ++k) {
            const int p = c[0] + k * P, q = c[1] + k * P, r = c[2] + k * P;
            for (std::array<int, 4> t : {std::array<int, 4>{p, q, r, r + P}, std::array<int, 4>{p, q, q + P, r + P},
                                         std::array<int, 4>{p, p + P, q + P, r + P}}) {
                const Vec3 x0 = s.points[t[0]];
                if ((s.points[t[1]] - x0).dot((s.points[t[2]] - x0).cross(s.points[t[3]] - x0)) < 0)
                    std::swap(t[1], t[2]);
                s.tetrahedra.push_back(t);
            }
        }
        std::array<int, 3> wall = c;
        const Vec3 centre = s.points[c[0]] + s.points[c[1]] + s.points[c[2]];
        if ((s.points[wall[1]] - s.points[wall[0]]).cross(s.points[wall[2]] - s.points[wall[0]]).dot(centre) < 0)
            std::swap(wall[1], wall[2]);
        s.cavity.push_back(wall);
    }
    return s;
}

std::string sphereScene(const ShellOctant& s) {
    const double mu = youngModulus / (2 * (1 + poisson));
    const double lambda = youngModulus * poisson / ((1 + poisson) * (1 - 2 * poisson));
    std::ostringstream fixed[3], tets, wall;
    for (std::size_t p = 0; p < s.points.size(); ++p)
        for (int axis = 0; axis < 3; ++axis)
            if (s.lattice[p % s.lattice.size()][axis] == 0)
                fixed[axis] << p << ' ';
    for (const auto& t : s.tetrahedra)
        tets << t[0] << ' ' << t[1] << ' ' << t[2] << ' ' << t[3] << "  ";
    for (const auto& t : s.cavity)
        wall << t[0] << ' ' << t[1] << ' ' << t[2] << "  ";
    std::ostringstream x;
    x.precision(17);
    x << R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="30" absoluteResidualStoppingThreshold="1e-12"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")"
      << test::TetBox::text(s.points) << R"(" tetrahedra=")" << tets.str() << R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet=")"
      << mu << ' ' << lambda << R"("/>
  <PartialFixedProjectiveConstraint fixedDirections="1 0 0" indices=")"
      << fixed[0].str() << R"("/>
  <PartialFixedProjectiveConstraint fixedDirections="0 1 0" indices=")"
      << fixed[1].str() << R"("/>
  <PartialFixedProjectiveConstraint fixedDirections="0 0 1" indices=")"
      << fixed[2].str() << R"("/>
  <Node name="cavity">
    <MeshTopology triangles=")"
      << wall.str() << R"("/>
    <SurfacePressureForceField pressure=")"
      << pressure << R"(" coneApex="0 0 0"/>
  </Node>
</Node>)";
    return x.str();
}

double lameDisplacement(double r) {
    const double d = youngModulus * (b * b * b - a * a * a);
    const double A = pressure * a * a * a * (1 - 2 * poisson) / d;
    const double B = pressure * a * a * a * b * b * b * (1 + poisson) / (2 * d);
    return A * r + B / (r * r);
}

/// The relative error of the radial displacement on the inner [0] and the outer [1] wall.
struct WallErrors {
    std::array<double, 2> worst{0, 0}; ///< at the worst point
    std::array<double, 2> mean{0, 0};  ///< signed, over the wall's points
};

WallErrors wallErrors(int n, int layers) {
    const ShellOctant s = shellOctant(n, layers);
    auto sim = test::makeSimulation(sphereScene(s));
    sim->step();
    sim->step(); // a second solve from the first's end: the solver's precision out of the way
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    WallErrors e;
    auto& worst = e.worst;
    auto& mean = e.mean;
    const int P = s.perLayer();
    for (int side = 0; side < 2; ++side) {
        const int layer = side == 0 ? 0 : layers;
        const double r = side == 0 ? a : b, u = lameDisplacement(r);
        for (int p = layer * P; p < (layer + 1) * P; ++p) {
            const Vec3 X = s.points[p];
            const double ur = (x[p] - X).dot(X.normalized());
            worst[side] = std::max(worst[side], std::abs(ur - u) / u);
            mean[side] += (ur - u) / u / P;
        }
    }
    std::printf("n %d, %d layers (%zu points, %zu tetrahedra): inner wall error %.2f %% (mean %.2f %%), outer %.2f %% "
                "(mean %.2f %%) (Lame u(a) "
                "%.6e m, u(b) %.6e m), %ld Newton iterations, %ld load increments\n",
                n, layers, s.points.size(), s.tetrahedra.size(), 100 * worst[0], 100 * mean[0], 100 * worst[1],
                100 * mean[1], lameDisplacement(a), lameDisplacement(b), sim->statistics().newtonIterations,
                sim->statistics().loadIncrements);
    return e;
}

// Halving the mesh size (n, layers) must cut the mean error about fourfold
// (second order; measured 2.8 then 3.5 on the inner wall); the finest mesh is within 3 % on
// average and 7 % at the worst point.
TEST(PressureLameSphere, InflatedShellConvergesToLame) {
    std::vector<WallErrors> e;
    for (const auto& [n, layers] : {std::pair{4, 2}, std::pair{8, 4}, std::pair{16, 8}})
        e.push_back(wallErrors(n, layers));
    for (std::size_t k = 1; k < e.size(); ++k)
        for (int side = 0; side < 2; ++side)
            EXPECT_LT(std::abs(e[k].mean[side]), 0.4 * std::abs(e[k - 1].mean[side]))
                << "mesh " << k << " side " << side;
    for (int side = 0; side < 2; ++side) {
        EXPECT_LT(std::abs(e.back().mean[side]), 0.03);
        EXPECT_LT(e.back().worst[side], 0.07);
    }
}

} // namespace
} // namespace flexgraph
