#pragma once
/// The base of TrianglePressureForceField and QuadPressureForceField (SOFA's
/// tags): a constant vector pressure P (N/m^2, force per unit area, any
/// direction) on chosen triangles or quads, each loaded with P times its
/// area at rest, shared equally by its corners (SOFA's rule; a quad's area
/// is that of its triangles (0 1 2) and (0 2 3)). The load does not follow
/// the surface, so it is a constant external force with potential
/// E = -sum_i f_i . x_i (J), zero stiffness, and total force P times the
/// loaded rest area exactly.
///
/// The elements are a list (`triangleList`, `quadList`: indices into the
/// topology's elements), or SOFA's plane selection: those whose corners all
/// have dmin < x . normal < dmax at rest. Exactly one of the two is required,
/// and it must select at least one element, except a list linked to an
/// engine's output (a BoxROI that found nothing): then, as in SOFA, the load
/// does nothing, with a warning.

#include <map>
#include <string>
#include <vector>

#include "components/mechanicalload/PressureSelection.h"
#include "framework/core/Node.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

template <class Element>
class ElementPressureForceField : public ForceField {
public:
    static constexpr int corners = static_cast<int>(std::tuple_size_v<Element>);
    static constexpr const char* noun = corners == 3 ? "triangle" : "quad";

    Data<Vec3> d_pressure{this, "pressure", Vec3::Zero(), "force per unit rest area (N/m^2), a vector"};
    Data<std::vector<Index>> d_list{this,
                                    corners == 3 ? "triangleList" : "quadList",
                                    {},
                                    corners == 3 ? "loaded triangles (indices into the topology's triangles)"
                                                 : "loaded quads (indices into the topology's quads)"};
    Data<Vec3> d_normal{this, "normal", Vec3::Zero(), "normal of the plane selection (instead of a list)"};
    Data<double> d_dmin{this, "dmin", 0.0, "plane selection: corners with dmin < x . normal < dmax at rest (m)"};
    Data<double> d_dmax{this, "dmax", 0.0, "plane selection: upper bound (m)"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology", "the elements; default: the topology in this node or an ancestor",
                              "Topology"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        const std::vector<Element>& elements = elementsOf(topology);
        requireElementsIn(elements, noun, topology.path(), *state_);
        const std::vector<Vec3> rest = state_->restCenters();
        std::map<Index, Vec3> perPoint; // ordered: the same sums in the same order every run
        for (Index k : selection(ctx, elements, rest, topology.path())) {
            const Element& e = elements[k];
            pressure::requireNonZeroArea(rest, {e.begin(), e.end()}, k, noun, topology.path());
            double area = 0;
            for (int c = 1; c + 1 < corners; ++c)
                area += pressure::doubleAreaVector(rest[e[0]], rest[e[c]], rest[e[c + 1]]).norm() / 2;
            for (Index i : e)
                perPoint.try_emplace(i, Vec3::Zero()).first->second += d_pressure.value() * (area / corners);
        }
        loads_.assign(perPoint.begin(), perPoint.end());
    }

    double energy(const Configuration& q) const override {
        double e = 0;
        for (const auto& [i, f] : loads_)
            e -= f.dot(q.point(state_->layout(), i));
        return e;
    }
    void addForce(const Configuration&, DofVector& f) const override {
        for (const auto& [i, load] : loads_)
            f.template segment<3>(dofIndex<Vec3Types>(state_->layout(), i)) += load;
    }
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}
    LoadKind loadKind() const override { return LoadKind::External; }
    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    static const std::vector<Element>& elementsOf(const Topology& t) {
        if constexpr (corners == 3)
            return t.triangles();
        else
            return t.quads();
    }

    std::vector<Index> selection(InitContext& ctx, const std::vector<Element>& elements, const std::vector<Vec3>& rest,
                                 const std::string& topology) const {
        const bool byPlane = d_dmin.value() != d_dmax.value();
        if (d_list.isSet() == byPlane)
            throw ComponentError(byPlane ? "give either " + d_list.name() +
                                               " or the plane selection (normal, dmin, "
                                               "dmax), not both"
                                         : "no " + std::string(noun) + "s to load: set " + d_list.name() +
                                               " or a plane selection (normal, dmin < dmax)");
        std::vector<Index> chosen;
        if (d_list.isSet()) {
            chosen = pressure::checkedElementList(d_list.value(), elements.size(), topology, d_list.name(),
                                                  std::string(noun) + "s");
        } else {
            if (d_normal.value() == Vec3::Zero())
                throw ComponentError("the plane selection needs a non-zero normal");
            for (std::size_t k = 0; k < elements.size(); ++k) {
                bool inside = true;
                for (Index i : elements[k])
                    inside = inside && pressure::inSlab(rest[i], d_normal.value(), d_dmin.value(), d_dmax.value());
                if (inside)
                    chosen.push_back(static_cast<Index>(k));
            }
        }
        if (chosen.empty() && d_list.source() != nullptr) { // an engine's selection that found nothing
            ctx.diagnostics().warning(location(), path(),
                                      d_list.name() + " (linked to " + d_list.source()->owner()->path() + "." +
                                          d_list.source()->name() + ") selects no " + noun +
                                          ": this load does nothing, as in SOFA");
            return chosen;
        }
        if (chosen.empty())
            throw ComponentError(
                (d_list.isSet() ? d_list.name() + " is empty" : "the plane selection holds no " + std::string(noun)) +
                ": the load would do nothing");
        return chosen;
    }

    const MechanicalState* state_ = nullptr;
    std::vector<std::pair<Index, Vec3>> loads_; ///< (point, constant force in N), ascending points
};

} // namespace flexgraph
