#pragma once
/// A configuration of a system of Vec3 points with every point at map(its
/// rest position): rigid motions, homogeneous deformations and folds for the
/// verification tests.

#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph::test {

template <class Map>
Configuration mapped(const MechanicalSystem& system, Map map) {
    Configuration q;
    system.restConfiguration(q);
    for (std::size_t i = 0; i < q.q.size(); i += 3) {
        const Vec3 x = map(Vec3(q.q[i], q.q[i + 1], q.q[i + 2]));
        for (int k = 0; k < 3; ++k)
            q.q[i + k] = x[k];
    }
    return q;
}

} // namespace flexgraph::test
