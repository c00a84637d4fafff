/// FEMMass<Vec3d> (SOFA's element-FEM API: template="Vec3,Prism", ...; SOFA's
/// TetrahedronFEMMass, HexahedronFEMMass and PrismFEMMass are aliases): the
/// consistent mass of tetrahedra, pyramids, prisms or hexahedra,
///   M_ab = integral rho N_a N_b dV  (components/fem/element/ConsistentMass.h),
/// with the density of the NodalMassDensity found through `nodalMassDensity`,
/// else in this node, then its ancestors (kg/m^3, interpolated from the
/// nodes). Kinetic energy 1/2 v^T M v; gravity is the potential
/// E = -g . sum_ab M_ab x_b = -sum_a m_a g . x_a, m_a the row sums.
/// Without a template the element is that of the topology, when it holds
/// elements of one kind only.

#include <optional>
#include <string>

#include "components/fem/element/ConsistentMass.h"
#include "components/mass/LumpedPointMass.h"
#include "components/mass/NodalMassDensity.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

using fem::element::ElementKind;

class FEMMass : public Mass {
public:
    Data<bool> d_separateGravity{this, "separateGravity", false,
                                 "SOFA: leave gravity out of the force and add it to the velocity; only false is "
                                 "accepted (gravity is a potential here)"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the elements; default: the topology in this node or an ancestor",
                              "Topology"};
    Link<NodalMassDensity> l_density{this, "nodalMassDensity",
                                     "the density; default: the NodalMassDensity in this node or an ancestor",
                                     "NodalMassDensity"};

    explicit FEMMass(std::optional<ElementKind> kind)
        : kind_(kind) {}

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        const NodalMassDensity& density = resolveDependency(ctx, *this, l_density, "nodal mass density");
        if (d_separateGravity.value())
            throw ComponentError("separateGravity=\"true\" is not supported: gravity is the mass's potential, so "
                                 "that the static and implicit solvers see it");
        const ElementKind kind = kind_ ? *kind_ : deduceKind(topology);
        if (fem::element::elementCount(kind, topology) == 0)
            throw ComponentError(topology.path() + " has no " + std::string(fem::element::kindPlural(kind)) +
                                 " (template Vec3d," + fem::element::kindName(kind) + ")");
        const std::vector<Vec3> rest = state_->restCenters();
        mass_ = fem::element::consistentMass(kind, topology, rest, density.perPoint(rest.size()), state_->path());
        points_.mass = mass_.rowSums;
        points_.gravity = node()->gravity();
    }

    double energy(const Configuration& q) const override { return points_.energy(q, state_->layout()); }
    void addForce(const Configuration&, DofVector& f) const override { points_.addForce(state_->layout(), f); }
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}
    void addMassMatrix(const Configuration&, MatrixAccumulator& M, double scale) const override {
        mass_.addMassMatrix(state_->layout(), M, scale);
    }
    double kineticEnergy(const Configuration&, const DofVector& v) const override {
        return mass_.kineticEnergy(state_->layout(), v);
    }
    std::vector<const MechanicalState*> states() const override { return {state_}; }

    /// The whole mass (kg), for tests and reports.
    double totalMass() const { return mass_.total(); }

private:
    static ElementKind deduceKind(const Topology& topology) {
        std::optional<ElementKind> found;
        for (ElementKind k :
             {ElementKind::Tetrahedron, ElementKind::Pyramid, ElementKind::Prism, ElementKind::Hexahedron})
            if (fem::element::elementCount(k, topology) > 0) {
                if (found)
                    throw ComponentError(topology.path() +
                                         " holds elements of several kinds: write the element "
                                         "with template=\"Vec3," +
                                         std::string(fem::element::kindName(k)) + "\" (or another)");
                found = k;
            }
        if (!found)
            throw ComponentError(topology.path() + " has no tetrahedra, pyramids, prisms or hexahedra");
        return *found;
    }

    std::optional<ElementKind> kind_;
    const MechanicalState* state_ = nullptr;
    fem::element::ConsistentMass mass_;
    LumpedPointMass points_; ///< the row sums, for gravity
};

template <int Kind>
class FEMMassOf final : public FEMMass {
public:
    FEMMassOf()
        : FEMMass(Kind < 0 ? std::nullopt : std::optional<ElementKind>(static_cast<ElementKind>(Kind))) {}
};

template <int Kind>
bool registerMass(std::vector<std::string> aliases) {
    const std::string element = Kind < 0 ? "" : fem::element::kindName(static_cast<ElementKind>(Kind));
    return registerComponent<FEMMassOf<Kind>>(
        {.tag = "FEMMass",
         .description = "Consistent mass of tetrahedra, pyramids, prisms or hexahedra from a NodalMassDensity "
                        "(SOFA's element-FEM API)",
         .templateName = element.empty() ? "Vec3d" : "Vec3d," + element,
         .aliases = std::move(aliases),
         .templateAliases = element.empty() ? std::vector<std::string>{"Vec3f"}
                                            : std::vector<std::string>{"Vec3f," + element, "Vec3d", "Vec3f"}});
}

const bool registered = registerMass<-1>({}) && registerMass<0>({"TetrahedronFEMMass"}) && registerMass<1>({}) &&
                        registerMass<2>({"PrismFEMMass"}) && registerMass<3>({"HexahedronFEMMass"});

} // namespace
} // namespace flexgraph
