#pragma once
/// The animation loop decides what one step of the whole scene does: call the
/// controllers, advance every mechanical system, move the clock.

#include "framework/core/Component.h"

namespace flexgraph {

class Simulation;

class AnimationLoop : public Component {
public:
    /// Advances the scene by dt; throws SceneError if a solver fails.
    virtual void step(Simulation& simulation, double dt) = 0;
    void compileInto(SystemBuilder& builder) override;
};

} // namespace flexgraph
