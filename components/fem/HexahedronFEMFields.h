#pragma once
/// SOFA's fields of HexahedronFEMForceField (method, youngModulus,
/// poissonRatio, updateStiffnessMatrix, the GPU gather sizes, the state and
/// topology links) and the element set they build, for the components on
/// one Vec3d state that share them: HexahedronFEMForceField (a ForceField)
/// and the *FEMForceFieldAndMass family (Masses). `Base` is ForceField or Mass.
///
/// SOFA's HexahedralFEMForceField variants call requireAxisAlignedBoxes:
/// their closed-form stiffness is the Gauss-integrated one on axis-aligned
/// boxes only, and they have no method small.

#include <string>
#include <vector>

#include "components/fem/HexahedronElementSet.h"
#include "framework/core/Node.h"
#include "framework/core/Text.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph::fem::hex {

Rule<std::vector<double>> positiveValues();
Rule<std::vector<double>> poissonValues();
/// Why the rest corners are not an axis-aligned box (edge 0-1 along +x, 0-3 along +y, 0-4 along +z), or "".
std::string notAnAxisAlignedBox(const Nodes& rest);

template <class Base>
class HexahedronFEMFields : public Base {
public:
    Data<std::string> d_method{this, "method", "large",
                               "small: linear elasticity; large: corotated, the frame by Gram-Schmidt of the "
                               "averaged x and y edges (SOFA's default); polar: corotated, the frame by polar "
                               "decomposition of the averaged edges",
                               rules::oneOf({"small", "large", "polar"})};
    Data<std::vector<double>> d_youngModulus{this,
                                             "youngModulus",
                                             {},
                                             "Young's modulus (Pa): one value, or one per hexahedron (required)",
                                             positiveValues()};
    Data<std::vector<double>> d_poissonRatio{this,
                                             "poissonRatio",
                                             {},
                                             "Poisson's ratio in (-1, 0.5): one value, or one per hexahedron "
                                             "(required)",
                                             poissonValues()};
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

    std::vector<const MechanicalState*> states() const override { return {state_}; }

protected:
    /// Resolves the state and the topology and checks the fields.
    const Topology& initFields(InitContext& ctx) {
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
                ctx.diagnostics().notice(this->location(), this->path(),
                                         d->name() + " has no effect: it sizes SOFA's GPU gather");
        method_ = d_method.value() == "small"   ? HexahedronMethod::Small
                  : d_method.value() == "polar" ? HexahedronMethod::Polar
                                                : HexahedronMethod::Large;
        methodName_ = d_method.value(); // evaluation reads no Data (ForceField.h)
        if (!uniformCounterpart_.empty() && method_ == HexahedronMethod::Small)
            throw ComponentError(this->tag() + " has no method small (SOFA's has large and polar); use " +
                                 uniformCounterpart_);
        if (topology.hexahedra().empty())
            throw ComponentError(topology.path() + " has no hexahedra");
        return topology;
    }

    /// The elements of the topology's hexahedra, each with the stiffness
    /// stiffnessOf(e, p0) (N/m) on its centred rest corners in its rest frame.
    template <class StiffnessOf>
    void buildElements(const Topology& topology, StiffnessOf&& stiffnessOf) {
        const std::vector<Hexahedron>& cells = topology.hexahedra();
        const std::vector<Vec3> rest = state_->restCenters();
        elements_.reset(*state_, cells.size());
        for (std::size_t e = 0; e < cells.size(); ++e) {
            const Nodes x = checkedRestCorners(e, cells[e], rest, state_->path());
            if (!uniformCounterpart_.empty())
                if (const std::string why = notAnAxisAlignedBox(x); !why.empty())
                    throw ComponentError("hexahedron " + std::to_string(e) + " (nodes " + cornerList(cells[e]) + ") " +
                                         why + ": SOFA's " + this->tag() +
                                         " integrates its stiffness in closed form for those only; use " +
                                         uniformCounterpart_ + ", which integrates any hexahedron");
            elements_.add(cells[e],
                          CorotatedHexahedron(method_, x, [&](const Nodes& p0) { return stiffnessOf(e, p0); }));
        }
    }

    /// youngModulus or poissonRatio of hexahedron e: one value for all, or one per hexahedron.
    static double perElement(const Data<std::vector<double>>& d, std::size_t e, std::size_t count) {
        const std::vector<double>& v = d.value();
        if (v.size() != 1 && v.size() != count)
            throw ComponentError(d.name() + " has " + std::to_string(v.size()) +
                                 " values: give one, or one per hexahedron (" + std::to_string(count) + ")");
        return v.size() == 1 ? v[0] : v[e];
    }

    /// Why q has no energy, for failure reports.
    std::string explainElements(const Configuration& q) const {
        const long e = elements_.firstUndefined(q);
        if (e < 0)
            return {};
        return "hexahedron " + std::to_string(e) + " (nodes " + cornerList(elements_.elements()[std::size_t(e)].nodes) +
               ") has no " + methodName_ + " frame: its averaged edges are " +
               (method_ == HexahedronMethod::Polar ? "inverted or flat (det <= 0)" : "parallel or zero");
    }

    /// For SOFA's HexahedralFEMForceField variants: axis-aligned boxes, no
    /// method small; `counterpart` is the tag to use otherwise.
    void requireAxisAlignedBoxes(std::string counterpart) { uniformCounterpart_ = std::move(counterpart); }

    const MechanicalState* state_ = nullptr;
    HexahedronMethod method_ = HexahedronMethod::Large;
    std::string methodName_;
    HexahedronElementSet elements_;

private:
    std::string uniformCounterpart_;
};

} // namespace flexgraph::fem::hex
