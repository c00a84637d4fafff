/// SOFA's element-FEM API force fields (its tags and fields, templated on the
/// state and the element: template="Vec3,Tetrahedron", "Vec3,Pyramid",
/// "Vec3,Prism", "Vec3,Hexahedron"; SOFA's per-element tag names, e.g.
/// PrismCorotationalFEMForceField, are aliases):
///
/// * LinearSmallStrainFEMForceField: linear elasticity, E = 1/2 u^T K u with
///   u = x - X and K = sum_q B^T C B w_q |det J| over the element's rule
///   (components/fem/element/: the shapes, their quadrature, IsoparametricElement).
/// * CorotationalFEMForceField: the same K, corotated with one rotation per
///   element, SOFA's polar rotation of the rigid (or affine) fit of the
///   nodes, with the exact energy of CorotatedElement.h (its force is SOFA's
///   up to a term quadratic in the corotated displacement; its stiffness is
///   the exact Hessian).
///
/// Without a template the element is that of the topology, when it holds
/// elements of one kind only. youngModulus and poissonRatio are required
/// (one value, or one per element). SOFA's scheduling fields
/// (computeForceStrategy, computeForceDerivStrategy, nbThreads,
/// taskSchedulerType) are accepted and change nothing: the sums run
/// sequentially, in element order, so results are bit-identical anyway.
/// Membrane and line elements (SOFA's Triangle, Quad, Edge templates) are not
/// provided: their templates are refused by the loader, listing these.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "components/fem/element/ElementSet.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

using fem::element::ElementKind;
using fem::element::RotationFit;

constexpr ElementKind kinds[] = {ElementKind::Tetrahedron, ElementKind::Pyramid, ElementKind::Prism,
                                 ElementKind::Hexahedron};

Rule<std::vector<double>> youngRule() {
    return {"each > 0 (Pa)", [](const std::vector<double>& v) {
                for (double e : v)
                    if (!(e > 0) || !std::isfinite(e))
                        return "every value must be a finite number > 0 (Pa), not " + text::formatDouble(e);
                return std::string();
            }};
}

Rule<std::vector<double>> poissonRule() {
    return {"each in (-1, 0.5)", [](const std::vector<double>& v) {
                for (double nu : v)
                    if (!(nu > -1 && nu < 0.5))
                        return "every value must be in (-1, 0.5), not " + text::formatDouble(nu) +
                               (nu >= 0.5 ? ": 0.5 is incompressible, where the linear element has no stiffness" : "");
                return std::string();
            }};
}

class ElementFEMForceField : public ForceField {
public:
    Data<std::vector<double>> d_youngModulus{
        this,
        "youngModulus",
        {},
        "Young's modulus (Pa): one value, or one per element; required (SOFA's default, 5000, is not assumed)",
        youngRule()};
    Data<std::vector<double>> d_poissonRatio{this,
                                             "poissonRatio",
                                             {},
                                             "Poisson's ratio in (-1, 0.5): one value, or one per element; required "
                                             "(SOFA's default, 0.45, is not assumed)",
                                             poissonRule()};
    Data<std::string> d_computeForceStrategy{
        this, "computeForceStrategy", "sequenced",
        "SOFA's scheduling of the force loop (parallel or sequenced); no effect on results here", strategyRule()};
    Data<std::string> d_computeForceDerivStrategy{
        this, "computeForceDerivStrategy", "sequenced",
        "SOFA's scheduling of the stiffness loop (parallel or sequenced); no effect on results here", strategyRule()};
    Data<int> d_nbThreads{this, "nbThreads", 0, "SOFA's task-scheduler size; no effect here"};
    Data<std::string> d_taskSchedulerType{this, "taskSchedulerType", "_default",
                                          "SOFA's task-scheduler kind; no effect here"};
    Data<double> d_elementSpace{this, "elementSpace", 0.125,
                                "SOFA's drawing gap between elements; display only, accepted with a notice"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the elements; default: the topology in this node or an ancestor",
                              "Topology"};

    explicit ElementFEMForceField(std::optional<ElementKind> kind)
        : kind_(kind) {}

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        for (const Data<std::vector<double>>* d : {&d_youngModulus, &d_poissonRatio})
            if (!d->isSet())
                throw ComponentError("set " + d->name() + ": flexgraph does not fall back to SOFA's default");
        if (d_elementSpace.isSet())
            ctx.diagnostics().notice(location(), path(), "elementSpace is display-only in SOFA; ignored");
        const ElementKind kind = kind_ ? *kind_ : deduceKind(topology);
        checkKind(kind);
        const std::size_t count = fem::element::elementCount(kind, topology);
        const std::vector<double> young = perElement(d_youngModulus, count);
        const std::vector<double> poisson = perElement(d_poissonRatio, count);
        const fem::element::ElementMaterial material{[young](std::size_t e) { return young[e]; },
                                                     [poisson](std::size_t e) {
                                                         return poisson[e];
                                                     }};
        elements_ = fem::element::makeElementSet(kind, topology, *state_, material, rotationFit());
    }

    double energy(const Configuration& q) const override { return elements_->energy(q); }
    void addForce(const Configuration& q, DofVector& f) const override { elements_->energyAndForce(q, f); }
    double energyAndForce(const Configuration& q, DofVector& f) const override {
        return elements_->energyAndForce(q, f);
    }
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        elements_->addStiffness(q, K, scale);
    }
    std::string explainInvalid(const Configuration& q) const override { return elements_->explainInvalid(q); }
    std::vector<const MechanicalState*> states() const override { return {state_}; }

protected:
    virtual RotationFit rotationFit() const = 0;
    /// Throws ComponentError when the fields do not apply to elements of `kind`.
    virtual void checkKind(ElementKind kind) const { (void)kind; }

private:
    static Rule<std::string> strategyRule() { return rules::oneOf({"parallel", "sequenced"}); }

    /// One value for all, or one per element, expanded to one per element.
    static std::vector<double> perElement(const Data<std::vector<double>>& d, std::size_t count) {
        const std::vector<double>& v = d.value();
        if (v.size() != 1 && v.size() != count)
            throw ComponentError(d.name() + " has " + std::to_string(v.size()) +
                                 " values: give one, or one per element (" + std::to_string(count) + ")");
        return v.size() == 1 ? std::vector<double>(count, v[0]) : v;
    }

    ElementKind deduceKind(const Topology& topology) const {
        std::optional<ElementKind> found;
        std::string present;
        for (ElementKind k : kinds)
            if (fem::element::elementCount(k, topology) > 0) {
                present += std::string(present.empty() ? "" : ", ") + fem::element::kindPlural(k);
                if (found)
                    throw ComponentError(topology.path() + " holds " + present +
                                         ": write the element with template=\"Vec3," + fem::element::kindName(k) +
                                         "\" (or another)");
                found = k;
            }
        if (!found)
            throw ComponentError(topology.path() +
                                 " has no tetrahedra, pyramids, prisms or hexahedra (the elements of this force "
                                 "field; membranes and edges are not provided)");
        return *found;
    }

    std::optional<ElementKind> kind_;
    const MechanicalState* state_ = nullptr;
    std::unique_ptr<fem::element::ElementSet> elements_;
};

class LinearSmallStrainFEMForceField : public ElementFEMForceField {
public:
    using ElementFEMForceField::ElementFEMForceField;

protected:
    RotationFit rotationFit() const override { return RotationFit::None; }
};

class CorotationalFEMForceField : public ElementFEMForceField {
public:
    Data<std::string> d_rotationMethod{
        this, "rotationMethod", "stable_polar",
        "the element's rotation: polar or stable_polar (the polar rotation of the rigid fit H = sum (x - c)(X - "
        "c0)^T, SOFA's default; the two agree wherever det H > 0, and an element with det H <= 0 has infinite "
        "energy here, where SOFA's stable variant still gives a rotation), polar_affine or stable_polar_affine "
        "(of the affine fit H (M0 / tr M0)^-1), hexahedron (hexahedra: the Gram-Schmidt frame of the averaged x "
        "and y edges), triangle (tetrahedra: the Gram-Schmidt frame of edges 0-1 and 0-2), identity (linear "
        "elasticity)",
        rules::oneOf(
            {"stable_polar", "polar", "stable_polar_affine", "polar_affine", "hexahedron", "triangle", "identity"})};

    using ElementFEMForceField::ElementFEMForceField;

protected:
    RotationFit rotationFit() const override {
        const std::string& m = d_rotationMethod.value();
        if (m == "identity")
            return RotationFit::None;
        if (m == "hexahedron" || m == "triangle")
            return RotationFit::Edges;
        return m.ends_with("affine") ? RotationFit::Affine : RotationFit::Rigid;
    }

    void checkKind(ElementKind kind) const override {
        const std::string& m = d_rotationMethod.value();
        if (m == "hexahedron" && kind != ElementKind::Hexahedron)
            throw ComponentError("rotationMethod=\"hexahedron\" (the frame of a hexahedron's averaged edges) "
                                 "applies to hexahedra, not " +
                                 std::string(fem::element::kindPlural(kind)) +
                                 "; SOFA offers it for Vec3,Hexahedron only");
        if (m == "triangle" && kind != ElementKind::Tetrahedron)
            throw ComponentError("rotationMethod=\"triangle\" (the frame of edges 0-1 and 0-2) applies to "
                                 "tetrahedra here, not " +
                                 std::string(fem::element::kindPlural(kind)) +
                                 "; SOFA offers it for Vec3,Tetrahedron and its triangles");
    }
};

/// The variant of `Base` for one element kind, or deducing it (nullopt).
template <class Base, int Kind>
class Variant final : public Base {
public:
    Variant()
        : Base(Kind < 0 ? std::nullopt : std::optional<ElementKind>(static_cast<ElementKind>(Kind))) {}
};

template <class Base, int Kind>
bool registerVariant(const char* tag, const char* description, std::vector<std::string> aliases) {
    const std::string element = Kind < 0 ? "" : fem::element::kindName(static_cast<ElementKind>(Kind));
    return registerComponent<Variant<Base, Kind>>(
        {.tag = tag,
         .description = description,
         .templateName = element.empty() ? "Vec3d" : "Vec3d," + element,
         .aliases = std::move(aliases),
         .templateAliases = element.empty() ? std::vector<std::string>{"Vec3f"}
                                            : std::vector<std::string>{"Vec3f," + element, "Vec3d", "Vec3f"}});
}

template <class Base>
bool registerAll(const char* tag, const char* suffix, const char* description) {
    const auto alias = [&](ElementKind k) {
        return std::vector<std::string>{fem::element::kindName(k) + std::string(suffix)};
    };
    return registerVariant<Base, -1>(tag, description, {}) &&
           registerVariant<Base, 0>(tag, description, alias(ElementKind::Tetrahedron)) &&
           registerVariant<Base, 1>(tag, description, {}) && // SOFA has no Pyramid* tag
           registerVariant<Base, 2>(tag, description, alias(ElementKind::Prism)) &&
           registerVariant<Base, 3>(tag, description, alias(ElementKind::Hexahedron));
}

const bool registered =
    registerAll<LinearSmallStrainFEMForceField>(
        "LinearSmallStrainFEMForceField", "LinearSmallStrainFEMForceField",
        "Linear elasticity on tetrahedra, pyramids, prisms or hexahedra (SOFA's element-FEM API), integrated by "
        "Gauss quadrature; exact energy, force and stiffness") &&
    registerAll<CorotationalFEMForceField>(
        "CorotationalFEMForceField", "CorotationalFEMForceField",
        "Corotational linear elasticity on tetrahedra, pyramids, prisms or hexahedra (SOFA's element-FEM API): "
        "one polar rotation per element, with an exact energy whose gradient and Hessian are the force and "
        "stiffness");

} // namespace
} // namespace flexgraph
