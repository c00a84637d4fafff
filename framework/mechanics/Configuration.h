#pragma once
/// A configuration of a compiled system: the coordinate vector q (see
/// StateTypes.h). Force fields read their points from it through their state's
/// layout, so one force field can be evaluated at many configurations (the
/// finite-difference harness, line searches, the planner's time samples).

#include <vector>

#include "framework/mechanics/StateTypes.h"

namespace flexgraph {

struct Configuration {
    std::vector<double> q;

    template <class Types>
    typename Types::Coord get(const StateLayout& s, Index i) const {
        return Types::read(q.data() + s.coordOffset + Types::coordSize * static_cast<int>(i));
    }
    template <class Types>
    void set(const StateLayout& s, Index i, const typename Types::Coord& c) {
        Types::write(c, q.data() + s.coordOffset + Types::coordSize * static_cast<int>(i));
    }

    Vec3 point(const StateLayout& s, Index i) const { return get<Vec3Types>(s, i); }
    Rigid3 frame(const StateLayout& s, Index i) const { return get<Rigid3Types>(s, i); }
};

/// Global DOF index of point i of a state.
template <class Types>
int dofIndex(const StateLayout& s, Index i) {
    return s.dofOffset + Types::dofSize * static_cast<int>(i);
}

} // namespace flexgraph
