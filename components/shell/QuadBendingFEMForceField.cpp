/// QuadBendingFEMForceField<Vec3d> (SOFA's tag and fields): the bilinear
/// Mindlin plate quad with its nodal rotations held at zero
/// (QuadPlateElement.h): a plane-stress membrane plus a transverse shear
/// layer, k G t |grad w|^2, on a topology's quads. The energy is
///   E = sum over quads of 1/2 (x - X)^T K (x - X)
/// with X the state's rest positions; force -K (x - X) and stiffness K are
/// exact. Only method="small" exists, as in SOFA.
///
/// What differs from SOFA (docs/verification.md, "Quad plates"):
///   * SOFA takes the global x and y axes as every quad's plane and z as its
///     normal, whatever the quad's orientation; flexgraph takes each quad's
///     own rest plane. The stiffness is the same for quads in a z = const
///     plane (it is isotropic in the plane), and a true one elsewhere, e.g.
///     on the cylinder of SOFA's example scene.
///   * SOFA measures each quad as a rectangle of sides |x1 - x0| and
///     |x3 - x0| of the current shape, at every evaluation (so its force has
///     no energy); flexgraph integrates the rest quad isoparametrically, which
///     is that rectangle's stiffness when the rest quad is a rectangle.
///   * SOFA's getPotentialEnergy reports an error and returns 0; here the
///     energy is E, and the force and stiffness are its derivatives.

#include <vector>

#include "components/shell/BilinearQuad.h"
#include "components/shell/QuadPlateElement.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

using Vec12 = Eigen::Matrix<double, 12, 1>;

struct PlateQuad {
    Quad nodes{};
    Vec12 rest;           ///< X of the four corners (m)
    shell::quad::Mat12 k; ///< K (N/m), world coordinates
};

class QuadBendingFEMForceField final : public ForceField {
public:
    Data<std::string> d_method{this, "method", "small",
                               "small: linear elasticity about the rest shape (SOFA implements no other)",
                               rules::oneOf({"small"})};
    Data<std::vector<double>> d_young{
        this, "youngModulus", {1000.0}, "Young's modulus (Pa), one value or one per quad; SOFA's default 1000"};
    Data<std::vector<double>> d_poisson{this,
                                        "poissonRatio",
                                        {0.45},
                                        "Poisson's ratio, plane stress, in (-1, 0.5]; one value or one per quad; "
                                        "SOFA's default 0.45"};
    Data<double> d_thickness{this, "thickness", 1.0, "thickness of the plate (m); SOFA's default 1",
                             rules::positive<double>()};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the quads; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override;

    double energy(const Configuration& q) const override {
        double e = 0;
        for (const PlateQuad& el : elements_) {
            const Vec12 u = displacement(q, el);
            e += 0.5 * u.dot(el.k * u);
        }
        return e;
    }
    void addForce(const Configuration& q, DofVector& f) const override {
        for (const PlateQuad& el : elements_) {
            const Vec12 force = -(el.k * displacement(q, el));
            for (int a = 0; a < 4; ++a)
                f.segment<3>(dof(el.nodes[a])) += force.segment<3>(3 * a);
        }
    }
    void addStiffness(const Configuration&, MatrixAccumulator& K, double scale) const override {
        for (const PlateQuad& el : elements_)
            for (int a = 0; a < 4; ++a)
                for (int b = 0; b < 4; ++b)
                    K.addBlock(dof(el.nodes[a]), dof(el.nodes[b]), scale * el.k.block<3, 3>(3 * a, 3 * b));
    }
    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    int dof(Index node) const { return dofIndex<Vec3Types>(state_->layout(), node); }
    Vec12 displacement(const Configuration& q, const PlateQuad& el) const {
        Vec12 u;
        for (int a = 0; a < 4; ++a)
            u.segment<3>(3 * a) = q.point(state_->layout(), el.nodes[a]);
        return u - el.rest;
    }
    /// One value, or one per quad: the value of quad i.
    double perQuad(const Data<std::vector<double>>& field, std::size_t i) const {
        return field.value()[field.value().size() > 1 ? i : 0];
    }
    void checkPerQuad(const Data<std::vector<double>>& field, std::size_t quads) const;

    const MechanicalState* state_ = nullptr;
    std::vector<PlateQuad> elements_;
};

void QuadBendingFEMForceField::checkPerQuad(const Data<std::vector<double>>& field, std::size_t quads) const {
    const std::size_t n = field.value().size();
    if (n != 1 && n != quads)
        throw ComponentError(field.name() + " has " + std::to_string(n) + " values: give one, or one per quad (" +
                             std::to_string(quads) + ")");
}

void QuadBendingFEMForceField::init(InitContext& ctx) {
    state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
    const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
    const std::vector<Quad>& quads = topology.quads();
    if (quads.empty())
        throw ComponentError(topology.path() + " has no quads");
    checkPerQuad(d_young, quads.size());
    checkPerQuad(d_poisson, quads.size());
    const std::vector<Vec3> rest = state_->restCenters();
    const bool perElement = d_young.value().size() > 1 || d_poisson.value().size() > 1; // name the quad in errors
    elements_.clear();
    elements_.reserve(quads.size());
    for (std::size_t i = 0; i < quads.size(); ++i) {
        const shell::quad::RestQuad geometry = shell::quad::makeRestQuad(quads[i], i, rest, state_->path());
        PlateQuad el;
        el.nodes = quads[i];
        for (int a = 0; a < 4; ++a)
            el.rest.segment<3>(3 * a) = rest[quads[i][a]];
        el.k = shell::quad::plateStiffness(geometry, perQuad(d_young, i), perQuad(d_poisson, i), d_thickness.value(),
                                           perElement ? "quad " + std::to_string(i) : "");
        elements_.push_back(el);
    }
}

const bool registered = registerComponent<QuadBendingFEMForceField>(
    {.tag = "QuadBendingFEMForceField",
     .description = "Bilinear Mindlin plate quads with the nodal rotations held at zero (SOFA's tag): a "
                    "plane-stress membrane and a transverse shear layer; exact energy, force and stiffness",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
