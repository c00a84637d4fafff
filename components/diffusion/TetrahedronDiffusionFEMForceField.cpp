/// TetrahedronDiffusionFEMForceField<Vec1d> (SOFA's tag and fields): linear
/// (P1) diffusion of a scalar field u, one Vec1 point per mesh vertex
/// (temperature in K, a concentration, a potential), on the tetrahedra of a
/// topology, with the geometry of a Vec3 state.
///
/// With the shape gradients g_a of tetrahedron e (rest volume V_e, diffusion
/// coefficient D_e, the rows of Dm^-1 and g_0 = -g_1 - g_2 - g_3) and SOFA's
/// transverse anisotropy A_e = I + (r - 1) d_e d_e^T (r = anisotropyRatio,
/// d_e the unit direction of transverseAnisotropyArray; A = I when r = 1),
///   K_ab = sum_e D_e V_e g_a . A_e g_b     (D in units of u's flux per gradient)
///   E = 1/2 u^T K u,   f = -K u,   stiffness K (constant, symmetric, K 1 = 0)
/// which is SOFA's edge form f_b += c_ab (u_a - u_b), c_ab = K_ab, written as
/// a matrix. With a MeshMatrixMass<Vec1,Vec3> of density rho c and an implicit
/// first-order Euler step this is the heat equation rho c du/dt = div(D grad u).
///
/// The geometry, as SOFA finds it: the Vec3 MechanicalState whose `tags` hold
/// tagMechanics (default "meca"), in this node, else in the nearest ancestor
/// holding one (two there are an error); its positions at init, read once, as
/// SOFA does. The topology is the `topology` link, else the one in context.
/// Element orientation does not matter (|V|, as SOFA); flat elements are
/// refused. drawConduc is a display attribute (accepted with a notice).

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

using Mat4 = Eigen::Matrix<double, 4, 4>;

struct DiffusionElement {
    std::array<Index, 4> nodes;
    Mat4 stiffness; ///< k_e(a, b) = D V g_a . A g_b
};

bool hasTag(const Component& c, const std::string& tag) {
    for (const std::string& t : c.d_tags.value())
        if (t == tag)
            return true;
    return false;
}

/// The Vec3 state tagged `tag` in `start` or its nearest ancestor holding one
/// (SOFA's getContext()->get(..., tag, SearchUp)); nullptr when none is.
MechanicalState* findTaggedPositions(const Node& start, const std::string& tag) {
    for (const Node* n = &start; n != nullptr; n = n->parent()) {
        MechanicalState* found = nullptr;
        std::string names;
        for (const auto& c : n->components()) {
            auto* s = dynamic_cast<MechanicalState*>(c.get());
            if (s == nullptr || s->kind() != StateKind::Vec3 || !hasTag(*s, tag))
                continue;
            if (found != nullptr)
                throw ComponentError("node " + n->path() + " has more than one Vec3 state tagged '" + tag + "' (" +
                                     found->name() + ", " + s->name() + "): tag only the one giving the geometry");
            found = s;
        }
        if (found != nullptr)
            return found;
    }
    return nullptr;
}

class TetrahedronDiffusionFEMForceField final : public ForceField {
public:
    Data<double> d_constantDiffusionCoefficient{this, "constantDiffusionCoefficient", 1.0,
                                                "D of every tetrahedron (flux per unit gradient, e.g. W/(m K) "
                                                "for heat); unused when tetraDiffusionCoefficient is given",
                                                rules::positive<double>()};
    Data<std::vector<double>> d_tetraDiffusionCoefficient{
        this,
        "tetraDiffusionCoefficient",
        {},
        "D per tetrahedron, in the topology's order (replaces the constant)",
        rules::allNonNegative<double>()};
    Data<double> d_anisotropyRatio{this, "anisotropyRatio", 1.0,
                                   "r: the diffusion along each tetrahedron's direction is r D, across it D (SOFA: "
                                   "r^2 > 1 for a faster direction); 1 is isotropic",
                                   rules::positive<double>()};
    Data<std::vector<Vec3>> d_anisotropyDirections{this,
                                                   "transverseAnisotropyArray",
                                                   {},
                                                   "a unit direction per tetrahedron; required when anisotropyRatio "
                                                   "is not 1, refused when it is"};
    Data<std::string> d_tagMechanics{this, "tagMechanics", "meca",
                                     "the tag of the Vec3 state giving the mesh's positions (m), looked up in this "
                                     "node, then its ancestors"};
    Link<MechanicalState> l_state{this, "mstate", "the Vec1 field; default: the state in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the tetrahedra; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec1Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        MechanicalState* geometry = findTaggedPositions(*node(), d_tagMechanics.value());
        if (geometry == nullptr)
            throw ComponentError("no Vec3 state tagged '" + d_tagMechanics.value() + "' in node " + node()->path() +
                                 " or its ancestors: tag the state holding the mesh's positions (tags=\"" +
                                 d_tagMechanics.value() + "\") or set tagMechanics");
        ctx.require(*geometry);
        const std::vector<Tetrahedron>& tetrahedra = topology.tetrahedra();
        if (tetrahedra.empty())
            throw ComponentError(topology.path() + " has no tetrahedra");
        if (geometry->size() != state_->size())
            throw ComponentError("the field " + state_->path() + " has " + std::to_string(state_->size()) +
                                 " points but the geometry " + geometry->path() + " has " +
                                 std::to_string(geometry->size()) + ": one value per mesh vertex is needed");
        const std::vector<double> coefficients = diffusionCoefficients(tetrahedra.size());
        const std::vector<Vec3> directions = anisotropyDirections(tetrahedra.size());
        const std::vector<Vec3> points = geometry->centers();
        elements_.clear();
        for (std::size_t e = 0; e < tetrahedra.size(); ++e)
            elements_.push_back(
                element(tetrahedra[e], e, points, coefficients[e], directions.empty() ? Vec3::Zero() : directions[e]));
    }

    double energy(const Configuration& q) const override {
        double e = 0;
        for (const DiffusionElement& el : elements_) {
            const Eigen::Vector4d u = values(q, el);
            e += 0.5 * u.dot(el.stiffness * u);
        }
        return e;
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        for (const DiffusionElement& el : elements_) {
            const Eigen::Vector4d ku = el.stiffness * values(q, el);
            for (int a = 0; a < 4; ++a)
                f[dof(el.nodes[a])] -= ku[a];
        }
    }

    void addStiffness(const Configuration&, MatrixAccumulator& K, double scale) const override {
        for (const DiffusionElement& el : elements_)
            for (int a = 0; a < 4; ++a)
                for (int b = 0; b < 4; ++b)
                    K.add(dof(el.nodes[a]), dof(el.nodes[b]), scale * el.stiffness(a, b));
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    int dof(Index node) const { return dofIndex<Vec1Types>(state_->layout(), node); }

    Eigen::Vector4d values(const Configuration& q, const DiffusionElement& el) const {
        Eigen::Vector4d u;
        for (int a = 0; a < 4; ++a)
            u[a] = q.get<Vec1Types>(state_->layout(), el.nodes[a])[0];
        return u;
    }

    std::vector<double> diffusionCoefficients(std::size_t count) const {
        const std::vector<double>& perTetrahedron = d_tetraDiffusionCoefficient.value();
        if (perTetrahedron.empty())
            return std::vector<double>(count, d_constantDiffusionCoefficient.value());
        if (d_constantDiffusionCoefficient.isSet())
            throw ComponentError("give constantDiffusionCoefficient or tetraDiffusionCoefficient, not both");
        if (perTetrahedron.size() != count)
            throw ComponentError("tetraDiffusionCoefficient has " + std::to_string(perTetrahedron.size()) +
                                 " values for " + std::to_string(count) + " tetrahedra");
        for (std::size_t e = 0; e < count; ++e)
            if (!std::isfinite(perTetrahedron[e]))
                throw ComponentError("tetraDiffusionCoefficient[" + std::to_string(e) + "] is not finite");
        return perTetrahedron;
    }

    /// The per-tetrahedron unit directions, or none when the diffusion is isotropic.
    std::vector<Vec3> anisotropyDirections(std::size_t count) const {
        const std::vector<Vec3>& d = d_anisotropyDirections.value();
        if (d_anisotropyRatio.value() == 1.0) {
            if (!d.empty())
                throw ComponentError("transverseAnisotropyArray is set but anisotropyRatio is 1 (isotropic), so it "
                                     "would do nothing: remove it or set the ratio");
            return {};
        }
        if (d.size() != count)
            throw ComponentError("anisotropyRatio is " + text::formatDouble(d_anisotropyRatio.value()) +
                                 ": transverseAnisotropyArray needs one direction per tetrahedron (" +
                                 std::to_string(count) + "), got " + std::to_string(d.size()));
        for (std::size_t e = 0; e < count; ++e)
            if (!(std::abs(d[e].norm() - 1) <= 1e-6)) // SOFA uses the vector as written: its length scales r
                throw ComponentError("transverseAnisotropyArray[" + std::to_string(e) + "] has length " +
                                     text::formatDouble(d[e].norm()) + ": give unit directions");
        return d;
    }

    DiffusionElement element(const Tetrahedron& t, std::size_t index, const std::vector<Vec3>& points,
                             double coefficient, const Vec3& direction) const {
        for (Index v : t)
            if (!indexBelow(v, points.size()))
                throw ComponentError("tetrahedron " + std::to_string(index) + " uses point " + std::to_string(v) +
                                     ", but the field has " + std::to_string(points.size()));
        Mat3 dm;
        for (int a = 0; a < 3; ++a)
            dm.col(a) = points[t[a + 1]] - points[t[0]];
        const double volume = std::abs(dm.determinant()) / 6;
        const double scale = dm.colwise().norm().maxCoeff();
        if (!(volume > 1e-12 * scale * scale * scale))
            throw ComponentError("tetrahedron " + std::to_string(index) + " is flat (volume " +
                                 text::formatDouble(volume) + " m^3)");
        Eigen::Matrix<double, 4, 3> g; // rows: the shape gradients (1/m)
        g.bottomRows<3>() = dm.inverse();
        g.row(0) = -g.bottomRows<3>().colwise().sum();
        Mat3 a = Mat3::Identity();
        if (!direction.isZero())
            a += (d_anisotropyRatio.value() - 1) * direction * direction.transpose();
        return {{t[0], t[1], t[2], t[3]}, coefficient * volume * g * a * g.transpose()};
    }

    const MechanicalState* state_ = nullptr;
    std::vector<DiffusionElement> elements_;
};

const bool registered = registerComponent<TetrahedronDiffusionFEMForceField>(
    {.tag = "TetrahedronDiffusionFEMForceField",
     .description = "Linear (P1) diffusion of a Vec1 field on tetrahedra, K_ab = sum_e D V grad N_a . A grad N_b, "
                    "E = 1/2 u^T K u, geometry from the Vec3 state tagged tagMechanics",
     .templateName = "Vec1d"});

} // namespace
} // namespace flexgraph
