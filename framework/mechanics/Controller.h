#pragma once
/// A component called around each animation step: controllers that update
/// references, exporters and monitors that record results.

#include <string>

#include "framework/core/Component.h"

namespace flexgraph {

struct StepInfo {
    double time = 0;             ///< simulated time (s) at the call
    double dt = 0;               ///< the step size (s)
    long step = 0;               ///< number of steps completed
    std::string outputDirectory; ///< where run outputs go ("" when not writing)
};

class Controller : public Component {
public:
    virtual void onSimulationStart(const StepInfo& info) { (void)info; }
    virtual void onBeginStep(const StepInfo& info) { (void)info; }
    virtual void onEndStep(const StepInfo& info) { (void)info; }
    virtual void onSimulationEnd(const StepInfo& info) { (void)info; }

    void compileInto(SystemBuilder& builder) override;
};

} // namespace flexgraph
