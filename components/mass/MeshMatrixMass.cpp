/// MeshMatrixMass<Vec3d> (SOFA's tag and fields): the mass of a mesh of
/// uniform density, from its topology's highest elements (kg).
///
/// Each element of density rho contributes rho times its consistent mass
/// matrix (ElementMassMatrices.h) between its vertices: a linear
/// tetrahedron of volume V, rho V / 20 (1 + delta_ij) I3; a triangle of area
/// A, rho A / 12 (1 + delta_ij) I3; an edge of length L, rho L / 6 (1 +
/// delta_ij) I3; a trilinear hexahedron, rho times the integral of N_i N_j
/// (2 x 2 x 2 Gauss points). With lumping="true", its row sums on each
/// vertex. Gravity is the potential E = -g . sum_ij M_ij x_j = -g . sum_i m_i
/// x_i, with m_i the lumped masses (each row of the consistent matrix sums to
/// m_i), so both forms weigh the same. massDensity (kg/m^3, kg/m^2 or kg/m)
/// or totalMass (kg, spread by measure) sets rho.

#include <cmath>

#include "components/mass/ElementMassMatrices.h"
#include "components/mass/LumpedPointMass.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class MeshMatrixMass final : public Mass {
public:
    Data<double> d_massDensity{this, "massDensity", 0.0,
                               "density: kg/m^3 on tetrahedra and hexahedra, kg/m^2 on triangles, kg/m on edges; "
                               "give this or totalMass",
                               rules::positive<double>()};
    Data<double> d_totalMass{this, "totalMass", 0.0,
                             "mass of the whole mesh (kg), spread by element volume (area, length); give this or "
                             "massDensity",
                             rules::positive<double>()};
    Data<bool> d_lumping{this, "lumping", false,
                         "lump the mass on the vertices (a diagonal matrix) instead of the consistent matrix"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology",
                              "the elements (tetrahedra, hexahedra, triangles, quads or edges, the first it has); "
                              "default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (d_massDensity.isSet() == d_totalMass.isSet())
            throw ComponentError("give exactly one of massDensity and totalMass");
        elements_ = mass::elementMassMatrices(topology, state_->restCenters(), state_->path());
        double total = 0;
        for (double measure : elements_.measures)
            total += measure;
        density_ = d_massDensity.isSet() ? d_massDensity.value() : d_totalMass.value() / total;
        const int n = elements_.nodesPerElement;
        points_.mass.assign(static_cast<std::size_t>(state_->size()), 0.0);
        for (std::size_t e = 0; e < elements_.size(); ++e)
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b)
                    points_.mass[elements_.elementNodes(e)[a]] += density_ * elements_.entry(e, a, b);
        points_.gravity = node()->gravity();
        lumping_ = d_lumping.value();
    }

    double energy(const Configuration& q) const override { return points_.energy(q, state_->layout()); }
    void addForce(const Configuration&, DofVector& f) const override { points_.addForce(state_->layout(), f); }
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}

    void addMassMatrix(const Configuration&, MatrixAccumulator& M, double scale) const override {
        const StateLayout& l = state_->layout();
        if (lumping_) {
            points_.addMassMatrix(l, M, scale);
            return;
        }
        const int n = elements_.nodesPerElement;
        for (std::size_t e = 0; e < elements_.size(); ++e) {
            const Index* nodes = elements_.elementNodes(e);
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b)
                    M.addBlock(dofIndex<Vec3Types>(l, nodes[a]), dofIndex<Vec3Types>(l, nodes[b]),
                               scale * density_ * elements_.entry(e, a, b) * Mat3::Identity());
        }
    }

    double kineticEnergy(const Configuration&, const DofVector& v) const override {
        const StateLayout& l = state_->layout();
        const auto velocity = [&](Index i) -> Vec3 {
            return v.segment<3>(dofIndex<Vec3Types>(l, i));
        };
        if (lumping_)
            return points_.kineticEnergy(l, v);
        // 1/2 sum_e sum_ab M_ab v_a . v_b
        const int n = elements_.nodesPerElement;
        double e = 0;
        for (std::size_t k = 0; k < elements_.size(); ++k) {
            const Index* nodes = elements_.elementNodes(k);
            for (int a = 0; a < n; ++a)
                for (int b = 0; b < n; ++b)
                    e += 0.5 * density_ * elements_.entry(k, a, b) * velocity(nodes[a]).dot(velocity(nodes[b]));
        }
        return e;
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    const MechanicalState* state_ = nullptr;
    mass::ElementMassMatrices elements_; ///< the elements and their mass matrices per unit density
    double density_ = 0;                 ///< rho (kg/m^3, kg/m^2 or kg/m)
    LumpedPointMass points_;             ///< the lumped (row-sum) mass per point, and gravity
    bool lumping_ = false;               ///< lumping, copied in init: evaluation reads no Data (ForceField.h)
};

const bool registered = registerComponent<MeshMatrixMass>(
    {.tag = "MeshMatrixMass",
     .description =
         "Consistent (or lumped) mass matrix of a mesh (tetrahedra, hexahedra, triangles, quads or edges) from a "
         "density or a total mass",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3d,double", "Vec3f"}});

} // namespace
} // namespace flexgraph
