#include "components/fem/HexahedronElementSet.h"

#include <cmath>
#include <limits>

#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/OrderedElementLoop.h"

namespace flexgraph::fem::hex {

void HexahedronElementSet::reset(const MechanicalState& state, std::size_t count) {
    state_ = &state;
    elements_.clear();
    elements_.reserve(count);
}

int HexahedronElementSet::dof(Index node) const {
    return dofIndex<Vec3Types>(state_->layout(), node);
}

Nodes HexahedronElementSet::corners(const Configuration& q, const Element& el) const {
    Nodes x;
    for (int a = 0; a < 8; ++a)
        x.col(a) = q.point(state_->layout(), el.nodes[a]);
    return x;
}

// The loops evaluate elements on the worker threads and sum here, in
// element order: the same numbers for any thread count (OrderedElementLoop.h).

double HexahedronElementSet::energy(const Configuration& q) const {
    double e = 0;
    forEachElementInOrder<double>(
        elements_.size(), [&](std::size_t k, double& w) { w = elements_[k].model.energy(corners(q, elements_[k])); },
        [&](std::size_t, double w) { e += w; });
    return std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
}

namespace {
/// One element's contribution to energyAndForce.
struct EnergyAndGradient {
    double energy;
    Vec24 gradient;
};
} // namespace

double HexahedronElementSet::energyAndForce(const Configuration& q, DofVector& f) const {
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
    return std::isfinite(e) ? e : std::numeric_limits<double>::infinity();
}

void HexahedronElementSet::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    forEachElementInOrder<Mat24>(
        elements_.size(), [&](std::size_t k, Mat24& h) { elements_[k].model.hessian(corners(q, elements_[k]), h); },
        [&](std::size_t k, const Mat24& h) {
            for (int a = 0; a < 8; ++a)
                for (int b = 0; b < 8; ++b)
                    K.addBlock(dof(elements_[k].nodes[a]), dof(elements_[k].nodes[b]),
                               scale * h.block<3, 3>(3 * a, 3 * b));
        });
}

long HexahedronElementSet::firstUndefined(const Configuration& q) const {
    for (std::size_t e = 0; e < elements_.size(); ++e)
        if (!elements_[e].model.defined(corners(q, elements_[e])))
            return long(e);
    return -1;
}

std::string cornerList(const Hexahedron& h) {
    std::string s;
    for (Index n : h)
        s += (s.empty() ? "" : " ") + std::to_string(n);
    return s;
}

Nodes checkedRestCorners(std::size_t e, const Hexahedron& h, const std::vector<Vec3>& rest,
                         const std::string& statePath) {
    Nodes x;
    for (int a = 0; a < 8; ++a) {
        if (!indexBelow(h[a], rest.size()))
            throw ComponentError("hexahedron " + std::to_string(e) + " uses point " + std::to_string(h[a]) + ", but " +
                                 statePath + " has " + std::to_string(rest.size()));
        x.col(a) = rest[h[a]];
    }
    const double smallest = smallestJacobian(x);
    if (!(smallest > 0))
        throw ComponentError(
            "hexahedron " + std::to_string(e) + " (nodes " + cornerList(h) +
            ") is inverted or degenerate in the rest shape: det(dX/dxi) = " + text::formatDouble(smallest) +
            " at a corner; corners 0 1 2 3 must turn counter-clockwise seen from 4 5 6 7");
    return x;
}

} // namespace flexgraph::fem::hex
