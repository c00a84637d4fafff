/// MeshMatrixMass<Vec1d> (SOFA's MeshMatrixMass template="Vec1,Vec3"): the
/// P1 mass matrix of a scalar field (one Vec1 point per mesh vertex) on a
/// tetrahedral mesh whose geometry is a Vec3 state, e.g. the heat capacity of
/// a temperature field, rho c int N_a N_b dV. The geometry is `geometryState`,
/// else, as SOFA does, the state found from the topology's node (its own,
/// then its ancestors'), which must then be a Vec3 state.
///
/// Each tetrahedron of rest volume V (from the geometry state's rest
/// positions, positively oriented, as MeshMatrixMass<Vec3d> requires) and
/// density rho adds rho V / 20 (1 + delta_ab) between its vertices a, b; with
/// lumping="true", its row sums rho V / 4 on each vertex. Gravity acts on a
/// Vec1 point through its first component, as for every Vec1 mass (SOFA's
/// DataTypes::set of the gravity vector): E = -g_x sum_a m_a u_a, m_a the
/// lumped masses. massDensity or totalMass (spread by volume) sets rho (units
/// of the field's capacity per m^3, or kg/m^3).

#include <string>
#include <vector>

#include "components/fem/RestTetrahedron.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

class ScalarMeshMatrixMass final : public Mass {
public:
    Data<double> d_massDensity{this, "massDensity", 0.0, "density (capacity per m^3); give this or totalMass",
                               rules::positive<double>()};
    Data<double> d_totalMass{this, "totalMass", 0.0, "the whole mesh's mass (capacity), spread by volume",
                             rules::positive<double>()};
    Data<bool> d_lumping{this, "lumping", false,
                         "lump the mass on the vertices (a diagonal matrix) instead of the consistent matrix"};
    Link<MechanicalState> l_state{this, "mstate", "the Vec1 field; default: the state in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the tetrahedra; default: the topology in this node or an ancestor",
                              "Topology"};
    Link<MechanicalState> l_geometry{this, "geometryState",
                                     "the Vec3 state whose rest positions (m) give the volumes; default: the state "
                                     "in the topology's node or its ancestors",
                                     "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec1Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        MechanicalState* geometry = l_geometry.get();
        if (geometry == nullptr)
            geometry = findInContext<MechanicalState>(*topology.node(), "mechanical state");
        if (geometry == nullptr || geometry->kind() != StateKind::Vec3)
            throw ComponentError(
                std::string("a MeshMatrixMass on a Vec1 field takes the tetrahedra's volumes from a Vec3 state: ") +
                (geometry == nullptr ? "none found from " + topology.path()
                                     : geometry->path() + " is " + geometry->templateName()) +
                "; set geometryState (SOFA's template \"Vec1,Vec3\")");
        ctx.require(*geometry);
        if (geometry->size() != state_->size())
            throw ComponentError("the field " + state_->path() + " has " + std::to_string(state_->size()) +
                                 " points but the geometry " + geometry->path() + " has " +
                                 std::to_string(geometry->size()));
        if (d_massDensity.isSet() == d_totalMass.isSet())
            throw ComponentError("give exactly one of massDensity and totalMass");
        tetrahedra_ = topology.tetrahedra();
        if (tetrahedra_.empty())
            throw ComponentError(topology.path() + " has no tetrahedra");
        const std::vector<Vec3> rest = geometry->restCenters();
        masses_.clear();
        double total = 0;
        for (std::size_t e = 0; e < tetrahedra_.size(); ++e) {
            masses_.push_back(fem::restEdges(tetrahedra_[e], e, rest, geometry->path()).determinant() / 6);
            total += masses_.back();
        }
        const double density = d_massDensity.isSet() ? d_massDensity.value() : d_totalMass.value() / total;
        lumped_.assign(rest.size(), 0.0);
        for (std::size_t e = 0; e < tetrahedra_.size(); ++e) {
            masses_[e] *= density;
            for (Index v : tetrahedra_[e])
                lumped_[v] += masses_[e] / 4;
        }
        gravity_ = node()->gravity().x();
        lumping_ = d_lumping.value();
    }

    double energy(const Configuration& q) const override {
        double e = 0;
        for (std::size_t i = 0; i < lumped_.size(); ++i)
            e -= lumped_[i] * gravity_ * value(q, static_cast<Index>(i));
        return e;
    }
    void addForce(const Configuration&, DofVector& f) const override {
        for (std::size_t i = 0; i < lumped_.size(); ++i)
            f[dof(static_cast<Index>(i))] += lumped_[i] * gravity_;
    }
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}

    void addMassMatrix(const Configuration&, MatrixAccumulator& M, double scale) const override {
        if (lumping_) {
            for (std::size_t i = 0; i < lumped_.size(); ++i)
                M.add(dof(static_cast<Index>(i)), dof(static_cast<Index>(i)), scale * lumped_[i]);
            return;
        }
        for (std::size_t e = 0; e < tetrahedra_.size(); ++e)
            for (int a = 0; a < 4; ++a)
                for (int b = 0; b < 4; ++b)
                    M.add(dof(tetrahedra_[e][a]), dof(tetrahedra_[e][b]),
                          scale * masses_[e] / 20 * (a == b ? 2.0 : 1.0));
    }

    double kineticEnergy(const Configuration&, const DofVector& v) const override {
        double e = 0;
        if (lumping_) {
            for (std::size_t i = 0; i < lumped_.size(); ++i)
                e += 0.5 * lumped_[i] * v[dof(static_cast<Index>(i))] * v[dof(static_cast<Index>(i))];
            return e;
        }
        for (std::size_t k = 0; k < tetrahedra_.size(); ++k) {
            // v^T M_e v with M_e = m/20 (1 + delta_ab): m/20 ((sum v)^2 + sum v^2).
            double sum = 0, squares = 0;
            for (Index i : tetrahedra_[k]) {
                sum += v[dof(i)];
                squares += v[dof(i)] * v[dof(i)];
            }
            e += 0.5 * masses_[k] / 20 * (sum * sum + squares);
        }
        return e;
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    int dof(Index i) const { return dofIndex<Vec1Types>(state_->layout(), i); }
    double value(const Configuration& q, Index i) const { return q.get<Vec1Types>(state_->layout(), i)[0]; }

    const MechanicalState* state_ = nullptr;
    std::vector<Tetrahedron> tetrahedra_;
    std::vector<double> masses_; ///< per tetrahedron, rho V
    std::vector<double> lumped_; ///< per point, the row sums of the consistent matrix
    double gravity_ = 0;         ///< the gravity's first component (m/s^2)
    bool lumping_ = false;       ///< lumping, copied in init: evaluation reads no Data (ForceField.h)
};

const bool registered = registerComponent<ScalarMeshMatrixMass>(
    {.tag = "MeshMatrixMass",
     .description = "P1 mass matrix (consistent or lumped) of a Vec1 field on tetrahedra, the volumes from a Vec3 "
                    "geometryState (SOFA's Vec1,Vec3)",
     .templateName = "Vec1d",
     .templateAliases = {"Vec1d,Vec3d"}});

} // namespace
} // namespace flexgraph
