/// MeshMatrixMass<Vec3d> (SOFA's tag and fields): the mass of a tetrahedral
/// mesh of uniform density, from its topology's tetrahedra (kg).
///
/// Each linear tetrahedron of volume V and density rho contributes the
/// consistent mass matrix rho V / 20 (1 + delta_ij) I3 between its vertices
/// i, j; with lumping="true", its row sums, rho V / 4 on each vertex. Gravity
/// is the potential E = -g . sum_ij M_ij x_j = -g . sum_i m_i x_i, with m_i
/// the lumped masses (each row of the consistent matrix sums to m_i), so
/// both forms weigh the same. massDensity (kg/m^3) or totalMass (kg, spread
/// by volume) sets rho.

#include <cmath>

#include "components/fem/RestTetrahedron.h"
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
    Data<double> d_massDensity{this, "massDensity", 0.0, "density (kg/m^3); give this or totalMass",
                               rules::positive<double>()};
    Data<double> d_totalMass{this, "totalMass", 0.0,
                             "mass of the whole mesh (kg), spread by volume; give this or massDensity",
                             rules::positive<double>()};
    Data<bool> d_lumping{this, "lumping", false,
                         "lump the mass on the vertices (a diagonal matrix) instead of the consistent matrix"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the tetrahedra; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (d_massDensity.isSet() == d_totalMass.isSet())
            throw ComponentError("give exactly one of massDensity and totalMass");
        tetrahedra_ = topology.tetrahedra();
        if (tetrahedra_.empty())
            throw ComponentError(topology.path() + " has no tetrahedra");
        const std::vector<Vec3> rest = state_->restCenters();
        volumes_.clear();
        double total = 0;
        for (std::size_t e = 0; e < tetrahedra_.size(); ++e) {
            const double volume = fem::restEdges(tetrahedra_[e], e, rest, state_->path()).determinant() / 6;
            volumes_.push_back(volume);
            total += volume;
        }
        const double density = d_massDensity.isSet() ? d_massDensity.value() : d_totalMass.value() / total;
        points_.mass.assign(rest.size(), 0.0);
        for (std::size_t e = 0; e < tetrahedra_.size(); ++e) {
            volumes_[e] *= density; // from here on: the element's mass
            for (Index v : tetrahedra_[e])
                points_.mass[v] += volumes_[e] / 4;
        }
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
        for (std::size_t e = 0; e < tetrahedra_.size(); ++e)
            for (int a = 0; a < 4; ++a)
                for (int b = 0; b < 4; ++b)
                    M.addBlock(dofIndex<Vec3Types>(l, tetrahedra_[e][a]), dofIndex<Vec3Types>(l, tetrahedra_[e][b]),
                               scale * volumes_[e] / 20 * (a == b ? 2.0 : 1.0) * Mat3::Identity());
    }

    double kineticEnergy(const Configuration&, const DofVector& v) const override {
        const StateLayout& l = state_->layout();
        const auto velocity = [&](Index i) -> Vec3 {
            return v.segment<3>(dofIndex<Vec3Types>(l, i));
        };
        if (lumping_)
            return points_.kineticEnergy(l, v);
        double e = 0;
        for (std::size_t k = 0; k < tetrahedra_.size(); ++k) {
            const Tetrahedron& t = tetrahedra_[k];
            // v^T M_e v with M_e = m/20 (1 + delta_ij): m/20 (|sum v|^2 + sum |v|^2).
            Vec3 sum = Vec3::Zero();
            double squares = 0;
            for (Index i : t) {
                sum += velocity(i);
                squares += velocity(i).squaredNorm();
            }
            e += 0.5 * volumes_[k] / 20 * (sum.squaredNorm() + squares);
        }
        return e;
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    const MechanicalState* state_ = nullptr;
    std::vector<Tetrahedron> tetrahedra_;
    std::vector<double> volumes_; ///< per tetrahedron, its mass after init (kg)
    LumpedPointMass points_;      ///< the lumped (row-sum) mass per point, and gravity
    bool lumping_ = false;        ///< lumping, copied in init: evaluation reads no Data (ForceField.h)
};

const bool registered = registerComponent<MeshMatrixMass>(
    {.tag = "MeshMatrixMass",
     .description = "Consistent (or lumped) mass matrix of a tetrahedral mesh from a density or a total mass",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3d,double", "Vec3f"}});

} // namespace
} // namespace flexgraph
