#pragma once
/// The cantilever of the linear tetrahedron's tests: a bar L x h x h = 100 x
/// 10 x 10 mm of TetBox cubes (n x n/5 x n/5, six tetrahedra each),
/// E = 10 MPa, nu = 0.3, every DOF of the face x = 0 fixed, a tip load P
/// along z on the face x = L shared by its nodes with the bilinear weights of
/// a uniform traction; as a flexgraph scene (StaticSolver, Newton to 1e-14 N)
/// and as a CalculiX input deck on the same C3D4 mesh.

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "components/state/MechanicalObject.h"

#include "support/Calculix.h"
#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph::test {

inline constexpr double length = 0.1, depth = 0.01; // m
inline constexpr double young = 1e7, poisson = 0.3; // Pa

struct Cantilever {
    TetBox mesh;
    std::vector<int> clamped, tip;
    std::vector<double> tipWeight; ///< share of the load per tip node, summing to 1

    explicit Cantilever(int n)
        : mesh(tetBox(n, n / 5, n / 5, Vec3(length, depth, depth))) {
        clamped = mesh.pointsOn(0, 0.0);
        tip = mesh.pointsOn(0, length);
        const int cells = n / 5;
        for (int p : tip) {
            const auto weight = [](double s) {
                return std::abs(s) < 1e-12 || std::abs(s - depth) < 1e-12 ? 0.5 : 1.0;
            };
            tipWeight.push_back(weight(mesh.points[p].y()) * weight(mesh.points[p].z()) / (cells * cells));
        }
    }

    std::string scene(const std::string& method, double load) const {
        std::ostringstream fixed, tipNodes, forces;
        forces.precision(17);
        for (int i : clamped)
            fixed << i << ' ';
        for (std::size_t k = 0; k < tip.size(); ++k) {
            tipNodes << tip[k] << ' ';
            forces << "0 0 " << load * tipWeight[k] << "  ";
        }
        std::ostringstream s;
        s << R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="50" absoluteResidualStoppingThreshold="1e-14"
                       relativeInitialStoppingThreshold="1e-12"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")"
          << mesh.positionText() << R"(" tetrahedra=")" << mesh.tetrahedraText() << R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronFEMForceField name="fem" method=")"
          << method << "\" youngModulus=\"" << young << "\" poissonRatio=\"" << poisson << R"("/>
  <FixedProjectiveConstraint indices=")"
          << fixed.str() << R"("/>
  <ConstantForceField indices=")"
          << tipNodes.str() << "\" forces=\"" << forces.str() << R"("/>
</Node>)";
        return s.str();
    }

    struct Solution {
        std::vector<Vec3> u;
        long newtonIterations;
    };

    Solution solve(const std::string& method, double load) const {
        auto sim = makeSimulation(scene(method, load));
        sim->step();
        const auto& x = componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        Solution s{{}, sim->statistics().newtonIterations};
        for (std::size_t n = 0; n < x.size(); ++n)
            s.u.push_back(x[n] - mesh.points[n]);
        return s;
    }

    double meanTipDeflection(const std::vector<Vec3>& u) const {
        double sum = 0;
        for (int p : tip)
            sum += u[static_cast<std::size_t>(p)].z();
        return sum / static_cast<double>(tip.size());
    }

    std::string calculixInput(double load, bool nonlinear) const {
        std::ostringstream s;
        s << "*HEADING\nflexgraph comparison: linear elastic cantilever, tip load\n" << calculixMesh(mesh);
        s << "*NSET, NSET=Nclamp\n";
        for (std::size_t k = 0; k < clamped.size(); ++k)
            s << clamped[k] + 1 << (k % 8 == 7 || k + 1 == clamped.size() ? "\n" : ", ");
        s << "*MATERIAL, NAME=Solid\n*ELASTIC\n"
          << ccxNumber(young) << ", " << ccxNumber(poisson) << '\n'
          << "*SOLID SECTION, ELSET=Eall, MATERIAL=Solid\n";
        if (nonlinear)
            s << "*STEP, NLGEOM, INC=1000\n*STATIC\n0.1, 1.0\n*CONTROLS, PARAMETERS=FIELD\n1e-9, 1e-9\n";
        else
            s << "*STEP\n*STATIC\n";
        s << "*BOUNDARY\nNclamp, 1, 3\n*CLOAD\n";
        for (std::size_t k = 0; k < tip.size(); ++k)
            s << tip[k] + 1 << ", 3, " << ccxNumber(load * tipWeight[k]) << '\n';
        s << "*NODE PRINT, NSET=Nall\nU\n*END STEP\n";
        return s.str();
    }
};

} // namespace flexgraph::test
