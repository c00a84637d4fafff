#include "components/fem/HexahedronElementSet.h"

#include <cmath>
#include <limits>

#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"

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

double HexahedronElementSet::energy(const Configuration& q) const {
    double e = 0;
    for (const Element& el : elements_)
        e += el.model.energy(corners(q, el));
    return std::isnan(e) ? std::numeric_limits<double>::infinity() : e;
}

double HexahedronElementSet::energyAndForce(const Configuration& q, DofVector& f) const {
    double e = 0;
    Vec24 g;
    for (const Element& el : elements_) {
        e += el.model.energyAndGradient(corners(q, el), g);
        if (!std::isfinite(e))
            return std::numeric_limits<double>::infinity();
        for (int a = 0; a < 8; ++a)
            f.segment<3>(dof(el.nodes[a])) -= g.segment<3>(3 * a);
    }
    return e;
}

void HexahedronElementSet::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    Mat24 h;
    for (const Element& el : elements_) {
        el.model.hessian(corners(q, el), h);
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                K.addBlock(dof(el.nodes[a]), dof(el.nodes[b]), scale * h.block<3, 3>(3 * a, 3 * b));
    }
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
