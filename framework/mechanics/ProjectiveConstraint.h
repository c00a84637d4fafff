#pragma once
/// A constraint imposed by projection (SOFA's projective constraints): it
/// removes DOFs from the solve. Fixed DOFs keep their value; their rows and
/// columns leave the linear systems.

#include <cstdint>
#include <vector>

#include "framework/core/Component.h"
#include "framework/mechanics/Configuration.h"

namespace flexgraph {

class ProjectiveConstraint : public Component {
public:
    /// Sets fixed[d] = 1 for every global DOF d this constraint fixes.
    virtual void markFixedDofs(std::vector<std::uint8_t>& fixed) const = 0;
    void compileInto(SystemBuilder& builder) override;
};

} // namespace flexgraph
