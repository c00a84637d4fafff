#pragma once
/// The hexahedral cantilever of the FEM verification tests: a 1 x 0.1 x 0.1 m
/// bar (E = 10 MPa, nu = 0.3) of cellsX x cellsYZ x cellsYZ cells on a
/// RegularGridTopology, clamped at x = 0, a total load in -y spread over the
/// tip face by the trapezoid rule, solved in statics; and Timoshenko's tip
/// deflection for it (shear coefficient 10 (1 + nu) / (12 + 11 nu)).

#include <sstream>
#include <string>
#include <vector>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph::test::cantilever {

constexpr double length = 1.0, side = 0.1;                 // m
constexpr double youngModulus = 1e7, poissonRatio = 0.3;   // Pa, -
constexpr double smallLoad = 0.025;                        // N: delta ~ 1e-4 m
constexpr double inertia = side * side * side * side / 12; // m^4

inline double timoshenko(double load) {
    const double shearModulus = youngModulus / (2 * (1 + poissonRatio));
    const double kappa = 10 * (1 + poissonRatio) / (12 + 11 * poissonRatio);
    return load * length * length * length / (3 * youngModulus * inertia) +
           load * length / (kappa * shearModulus * side * side);
}

struct Result {
    double tipDeflection = 0; ///< mean -u_y of the tip face (m)
    long newtonIterations = 0;
    std::vector<Vec3> positions; ///< the equilibrium (m)
};

/// Solves the bar with `elements` (XML put after the state: the force field,
/// with youngModulus and poissonRatio as above) under `load` (N).
inline Result solve(int cellsX, int cellsYZ, const std::string& elements, double load) {
    const int nx = cellsX + 1, n = cellsYZ + 1;
    const auto node = [&](int i, int j, int k) {
        return i + nx * (j + n * k);
    };
    std::ostringstream clamped, tip, forces;
    forces.precision(17);
    std::vector<int> tipNodes;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j) {
            clamped << node(0, j, k) << ' ';
            tip << node(cellsX, j, k) << ' ';
            tipNodes.push_back(node(cellsX, j, k));
            const auto weight = [&](int s) {
                return s == 0 || s == cellsYZ ? 0.5 : 1.0;
            };
            forces << "0 " << -load * weight(j) * weight(k) / (cellsYZ * cellsYZ) << " 0  ";
        }
    std::ostringstream s;
    s << R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="50" absoluteResidualStoppingThreshold="1e-12"
                       relativeInitialStoppingThreshold="1e-11"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <RegularGridTopology name="grid" n=")"
      << nx << ' ' << n << ' ' << n << R"(" min="0 0 0" max="1 0.1 0.1"/>
  <MechanicalObject name="dofs"/>
  )" << elements
      << R"(
  <FixedProjectiveConstraint indices=")"
      << clamped.str() << R"("/>
  <ConstantForceField indices=")"
      << tip.str() << R"(" forces=")" << forces.str() << R"("/>
</Node>)";
    auto sim = makeSimulation(s.str());
    const std::vector<Vec3> x0 = componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    sim->step();
    const auto& x = componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
    Result r;
    for (int p : tipNodes)
        r.tipDeflection += (x0[p].y() - x[p].y()) / static_cast<double>(tipNodes.size());
    r.newtonIterations = sim->statistics().newtonIterations;
    r.positions = x;
    return r;
}

} // namespace flexgraph::test::cantilever
