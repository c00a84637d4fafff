/// HexahedronFEMForceField<Vec3d> (SOFA's tag and fields): corotational
/// linear elasticity on trilinear hexahedra, from a RegularGridTopology or
/// any topology with hexahedra (MeshTopology, loaders), corners in SOFA's
/// order (components/fem/HexahedronShape.h).
///
/// Per element (CorotatedHexahedron.h): the stiffness K of the trilinear
/// element by 2 x 2 x 2 Gauss points in its rest frame, and the energy
/// E = 1/2 u^T K u of the corotated displacement u = Q^T (x - c) - p0, Q the
/// frame of `method`: small (the identity: linear elasticity), large
/// (Gram-Schmidt of the averaged x and y edges), polar (the polar
/// decomposition of the averaged edges). The force is -dE/dx exactly, which
/// is SOFA's corotated force plus a term quadratic in u (zero at rest and
/// under rigid motions); the stiffness is the exact Hessian.
///
/// HexahedralFEMForceField (SOFA's other hexahedron, for dynamic
/// topologies) is the same element where SOFA computes the same stiffness:
/// its closed-form integral holds for axis-aligned rectangular boxes, so
/// that tag refuses any other rest shape, and `small`, which it lacks.

#include <cmath>
#include <string>
#include <vector>

#include "components/fem/CorotatedHexahedron.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/OrderedElementLoop.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

using fem::hex::CorotatedHexahedron;
using fem::hex::HexahedronMethod;
using fem::hex::Mat24;
using fem::hex::Nodes;
using fem::hex::Vec24;

Rule<std::vector<double>> positiveList() {
    return {"each > 0", [](const std::vector<double>& v) {
                for (double x : v)
                    if (!(x > 0))
                        return "every value must be > 0, not " + printValue(x);
                return std::string();
            }};
}

Rule<std::vector<double>> poissonList() {
    return {"each in (-1, 0.5)", [](const std::vector<double>& v) {
                for (double x : v)
                    if (!(x > -1 && x < 0.5))
                        return "every value must be in (-1, 0.5), not " + printValue(x) +
                               (x >= 0.5 ? ": 0.5 is incompressible, where the linear element has no stiffness to "
                                           "give (lambda is infinite)"
                                         : "");
                return std::string();
            }};
}

std::string cornerList(const Hexahedron& h) {
    std::string s;
    for (Index n : h)
        s += (s.empty() ? "" : " ") + std::to_string(n);
    return s;
}

class HexahedronFEMForceField : public ForceField {
public:
    Data<std::string> d_method{this, "method", "large",
                               "small: linear elasticity; large: corotated, the frame by Gram-Schmidt of the "
                               "averaged x and y edges (SOFA's default); polar: corotated, the frame by polar "
                               "decomposition of the averaged edges",
                               rules::oneOf({"small", "large", "polar"})};
    Data<std::vector<double>> d_youngModulus{
        this, "youngModulus", {}, "Young's modulus (Pa): one value, or one per hexahedron (required)", positiveList()};
    Data<std::vector<double>> d_poissonRatio{this,
                                             "poissonRatio",
                                             {},
                                             "Poisson's ratio in (-1, 0.5): one value, or one per hexahedron "
                                             "(required)",
                                             poissonList()};
    Data<bool> d_updateStiffnessMatrix{this, "updateStiffnessMatrix", false,
                                       "SOFA: recompute K on the deformed shape each step; only false is accepted "
                                       "(K stays the rest shape's, so that the element has an energy)"};
    Data<std::string> d_gatherPt{this, "gatherPt", "",
                                 "SOFA's GPU gather size; accepted with a notice, no effect (no GPU version here)"};
    Data<std::string> d_gatherBsize{this, "gatherBsize", "",
                                    "SOFA's GPU gather block size; accepted with a notice, no effect (no GPU "
                                    "version here)"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the hexahedra; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        for (const Data<std::vector<double>>* d : {&d_youngModulus, &d_poissonRatio})
            if (!d->isSet())
                throw ComponentError("set " + d->name() + ": flexgraph does not fall back to SOFA's default");
        if (d_updateStiffnessMatrix.value())
            throw ComponentError("updateStiffnessMatrix=\"true\" is not supported: the stiffness is the rest "
                                 "shape's, which is what gives the element an energy");
        for (const Data<std::string>* d : {&d_gatherPt, &d_gatherBsize})
            if (d->isSet())
                ctx.diagnostics().notice(location(), path(), d->name() + " has no effect: it sizes SOFA's GPU gather");
        method_ = d_method.value() == "small"   ? HexahedronMethod::Small
                  : d_method.value() == "polar" ? HexahedronMethod::Polar
                                                : HexahedronMethod::Large;
        methodName_ = d_method.value(); // evaluation reads no Data (ForceField.h)
        checkMethod();
        buildElements(topology);
    }

    // The loops evaluate elements on the worker threads and sum here, in
    // element order: the same numbers for any thread count (OrderedElementLoop.h).

    double energy(const Configuration& q) const override {
        double e = 0;
        forEachElementInOrder<double>(
            elements_.size(), [&](std::size_t k, double& w) { w = elements_[k].model.energy(corners(q, elements_[k])); },
            [&](std::size_t, double w) { e += w; });
        return std::isnan(e) ? invalidEnergy : e;
    }

    void addForce(const Configuration& q, DofVector& f) const override { energyAndForce(q, f); }

    double energyAndForce(const Configuration& q, DofVector& f) const override {
        double e = 0;
        forEachElementInOrder<EnergyAndGradient>(
            elements_.size(),
            [&](std::size_t k, EnergyAndGradient& r) {
                r.energy = elements_[k].model.energyAndGradient(corners(q, elements_[k]), r.gradient);
            },
            [&](std::size_t k, const EnergyAndGradient& r) {
                e += r.energy;
                if (!std::isfinite(e))
                    return; // the configuration is rejected: f no longer matters
                for (int a = 0; a < 8; ++a)
                    f.segment<3>(dof(elements_[k].nodes[a])) -= r.gradient.segment<3>(3 * a);
            });
        return std::isfinite(e) ? e : invalidEnergy;
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        forEachElementInOrder<Mat24>(
            elements_.size(), [&](std::size_t k, Mat24& h) { elements_[k].model.hessian(corners(q, elements_[k]), h); },
            [&](std::size_t k, const Mat24& h) {
                for (int a = 0; a < 8; ++a)
                    for (int b = 0; b < 8; ++b)
                        K.addBlock(dof(elements_[k].nodes[a]), dof(elements_[k].nodes[b]),
                                   scale * h.block<3, 3>(3 * a, 3 * b));
            });
    }

    std::string explainInvalid(const Configuration& q) const override {
        for (std::size_t e = 0; e < elements_.size(); ++e)
            if (!elements_[e].model.defined(corners(q, elements_[e])))
                return "hexahedron " + std::to_string(e) + " (nodes " + cornerList(elements_[e].nodes) + ") has no " +
                       d_method.value() + " frame: its averaged edges are " +
                       (method_ == HexahedronMethod::Polar ? "inverted or flat (det <= 0)" : "parallel or zero");
        return {};
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

protected:
    /// SOFA's HexahedralFEMForceField narrows what is accepted.
    virtual void checkMethod() const {}
    virtual void checkRestShape(std::size_t index, const Hexahedron& h, const Nodes& rest) const {
        (void)index, (void)h, (void)rest;
    }

private:
    struct Element {
        Hexahedron nodes;
        CorotatedHexahedron model;
    };
    /// One element's contribution to energyAndForce.
    struct EnergyAndGradient {
        double energy;
        Vec24 gradient;
    };

    int dof(Index node) const { return dofIndex<Vec3Types>(state_->layout(), node); }

    Nodes corners(const Configuration& q, const Element& el) const {
        Nodes x;
        for (int a = 0; a < 8; ++a)
            x.col(a) = q.point(state_->layout(), el.nodes[a]);
        return x;
    }

    /// One value for all, or one per hexahedron.
    static double perElement(const Data<std::vector<double>>& d, std::size_t e, std::size_t count) {
        const std::vector<double>& v = d.value();
        if (v.size() != 1 && v.size() != count)
            throw ComponentError(d.name() + " has " + std::to_string(v.size()) +
                                 " values: give one, or one per hexahedron (" + std::to_string(count) + ")");
        return v.size() == 1 ? v[0] : v[e];
    }

    void buildElements(const Topology& topology) {
        const std::vector<Hexahedron>& cells = topology.hexahedra();
        if (cells.empty())
            throw ComponentError(topology.path() + " has no hexahedra");
        const std::vector<Vec3> rest = state_->restCenters();
        elements_.clear();
        elements_.reserve(cells.size());
        for (std::size_t e = 0; e < cells.size(); ++e) {
            const Nodes x = restCorners(e, cells[e], rest);
            checkRestShape(e, cells[e], x);
            elements_.push_back({cells[e], CorotatedHexahedron(method_, x, perElement(d_youngModulus, e, cells.size()),
                                                               perElement(d_poissonRatio, e, cells.size()))});
        }
    }

    Nodes restCorners(std::size_t e, const Hexahedron& h, const std::vector<Vec3>& rest) const {
        Nodes x;
        for (int a = 0; a < 8; ++a) {
            if (!indexBelow(h[a], rest.size()))
                throw ComponentError("hexahedron " + std::to_string(e) + " uses point " + std::to_string(h[a]) +
                                     ", but " + state_->path() + " has " + std::to_string(rest.size()));
            x.col(a) = rest[h[a]];
        }
        const double smallest = fem::hex::smallestJacobian(x);
        if (!(smallest > 0))
            throw ComponentError(
                "hexahedron " + std::to_string(e) + " (nodes " + cornerList(h) +
                ") is inverted or degenerate in the rest shape: det(dX/dxi) = " + text::formatDouble(smallest) +
                " at a corner; corners 0 1 2 3 must turn counter-clockwise seen from 4 5 6 7");
        return x;
    }

    const MechanicalState* state_ = nullptr;
    HexahedronMethod method_ = HexahedronMethod::Large;
    std::string methodName_;
    std::vector<Element> elements_;
};

/// SOFA's HexahedralFEMForceField: large or polar, on axis-aligned boxes
/// (edge 0-1 along +x, 0-3 along +y, 0-4 along +z), where its closed-form
/// stiffness is the Gauss-integrated one used here.
class HexahedralFEMForceField final : public HexahedronFEMForceField {
protected:
    void checkMethod() const override {
        if (d_method.value() == "small")
            throw ComponentError("HexahedralFEMForceField has no method small (SOFA's has large and polar); use "
                                 "HexahedronFEMForceField");
    }

    void checkRestShape(std::size_t index, const Hexahedron& h, const Nodes& rest) const override {
        const Vec3 low = rest.col(0), size = rest.col(6) - rest.col(0);
        double misfit = 0;
        for (int a = 0; a < 8; ++a) {
            const Vec3 box = low + (fem::hex::cornerSign(a) + Vec3::Ones()).cwiseProduct(size) / 2;
            misfit = std::max(misfit, (rest.col(a) - box).cwiseAbs().maxCoeff());
        }
        if (!(misfit <= 1e-9 * size.cwiseAbs().maxCoeff()) || !(size.minCoeff() > 0))
            throw ComponentError("hexahedron " + std::to_string(index) + " (nodes " + cornerList(h) +
                                 ") is not an axis-aligned box with edge 0-1 along +x, 0-3 along +y, 0-4 along "
                                 "+z: SOFA's HexahedralFEMForceField integrates its stiffness in closed form for "
                                 "those only; use HexahedronFEMForceField, which integrates any hexahedron");
    }
};

const bool registered =
    registerComponent<HexahedronFEMForceField>(
        {.tag = "HexahedronFEMForceField",
         .description = "Corotational linear elasticity on trilinear hexahedra (SOFA's method small, large, "
                        "polar), with an energy whose gradient and Hessian are the force and stiffness",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}}) &&
    registerComponent<HexahedralFEMForceField>(
        {.tag = "HexahedralFEMForceField",
         .description = "SOFA's HexahedralFEMForceField: HexahedronFEMForceField's element (large, polar) on "
                        "axis-aligned boxes, where SOFA's closed-form stiffness is the same",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
