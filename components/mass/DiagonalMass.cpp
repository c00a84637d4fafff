/// DiagonalMass<Vec3d> (SOFA's tag and fields): a lumped (diagonal) mass on
/// the points of a mesh (kg). Each element of uniform density rho gives its
/// mass equally to its vertices:
///     tetrahedron  rho V / 4 to each of its 4 vertices   (rho in kg/m^3)
///     triangle     rho A / 3 to each of its 3 vertices   (rho in kg/m^2)
///     quad         rho A / 4 to each of its 4 vertices   (rho in kg/m^2)
///     edge         rho L / 2 to each of its 2 vertices   (rho in kg/m)
///     hexahedron   rho V / 8 to each of its 8 vertices   (rho in kg/m^3; V of
///                  the trilinear element, as SOFA splits it)
/// using the topology's highest elements. On tetrahedra this is
/// MeshMatrixMass with lumping="true". The mass is set by exactly one of
/// massDensity, totalMass (spread by measure) or vertexMass (one value per
/// point). Gravity is the potential E = -sum_i m_i g . x_i.

#include <cmath>

#include "components/mass/ElementMassMatrices.h"
#include "components/mass/LumpedPointMass.h"
#include "components/topology/TopologyChoice.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

Rule<std::vector<double>> allPositive() {
    return {"each > 0", [](const std::vector<double>& v) {
                for (double m : v)
                    if (!(m > 0))
                        return std::string("every mass must be > 0 (kg)");
                return std::string();
            }};
}

class DiagonalMass final : public Mass {
public:
    Data<std::vector<double>> d_vertexMass{this,
                                           "vertexMass",
                                           {},
                                           "mass of each point (kg), one value per point; or give massDensity or "
                                           "totalMass",
                                           allPositive()};
    Data<double> d_massDensity{
        this, "massDensity", 0.0,
        "density: kg/m^3 on tetrahedra and hexahedra, kg/m^2 on triangles and quads, kg/m on edges; or "
        "give "
        "totalMass or vertexMass",
        rules::positive<double>()};
    Data<double> d_totalMass{this, "totalMass", 0.0,
                             "mass of the whole mesh (kg), spread by element volume (area, length); or give "
                             "massDensity or vertexMass",
                             rules::positive<double>()};
    Data<bool> d_computeMassOnRest{this, "computeMassOnRest", false,
                                   "measure the elements at the rest positions instead of the initial positions"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the elements; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const int given = d_vertexMass.isSet() + d_massDensity.isSet() + d_totalMass.isSet();
        if (given != 1)
            throw ComponentError("give exactly one of massDensity, totalMass and vertexMass");
        const std::size_t n = static_cast<std::size_t>(state_->size());
        if (d_vertexMass.isSet()) {
            if (d_vertexMass.value().size() != n)
                throw ComponentError("vertexMass has " + std::to_string(d_vertexMass.value().size()) + " values but " +
                                     state_->path() + " has " + std::to_string(n) + " points");
            points_.mass = d_vertexMass.value();
        } else {
            const Topology& topology = linkedOrVolumeTopology(ctx, *this, l_topology); // TopologyChoice.h
            lumpElements(topology, n);
        }
        points_.gravity = node()->gravity();
    }

    double energy(const Configuration& q) const override { return points_.energy(q, state_->layout()); }
    void addForce(const Configuration&, DofVector& f) const override { points_.addForce(state_->layout(), f); }
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}
    void addMassMatrix(const Configuration&, MatrixAccumulator& M, double scale) const override {
        points_.addMassMatrix(state_->layout(), M, scale);
    }
    double kineticEnergy(const Configuration&, const DofVector& v) const override {
        return points_.kineticEnergy(state_->layout(), v);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    /// Each element's measure (m^3, m^2 or m) spread equally to its vertices, then scaled by the density.
    void lumpElements(const Topology& topology, std::size_t n) {
        const std::vector<Vec3> x = d_computeMassOnRest.value() ? state_->restCenters() : state_->centers();
        const mass::ElementMassMatrices elements = mass::elementMassMatrices(topology, x, state_->path());
        points_.mass.assign(n, 0.0);
        double total = 0;
        const int perElement = elements.nodesPerElement;
        for (std::size_t e = 0; e < elements.size(); ++e) {
            for (int a = 0; a < perElement; ++a)
                points_.mass[elements.elementNodes(e)[a]] += elements.measures[e] / perElement;
            total += elements.measures[e];
        }
        const double density = d_massDensity.isSet() ? d_massDensity.value() : d_totalMass.value() / total;
        for (double& m : points_.mass)
            m *= density;
    }

    const MechanicalState* state_ = nullptr;
    LumpedPointMass points_;
};

const bool registered = registerComponent<DiagonalMass>(
    {.tag = "DiagonalMass",
     .description =
         "Lumped mass of a mesh: each tetrahedron (hexahedron, triangle, quad, edge) gives its mass equally to "
         "its vertices",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3d,double", "Vec3f"}});

} // namespace
} // namespace flexgraph
