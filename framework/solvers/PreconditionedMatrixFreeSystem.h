#pragma once
/// PreconditionedMatrixFreeSystem: SOFA's (v25) home of the PCG's refresh
/// rate. In SOFA it is the PCG's matrix-free linear system and links the
/// preconditioner's assembled system; here the PCG works on the assembled
/// Newton matrix anyway, so what remains is `assemblingRate` (alias
/// update_step): the preconditioner is refactorised every this many Newton
/// solves, the rate a PCGLinearSolver linked to it (`linearSystem`, or the one
/// in its node) uses instead of its own, deprecated, update_step.

#include "framework/core/Component.h"
#include "framework/core/Data.h"

namespace flexgraph {

class PreconditionedMatrixFreeSystem final : public Component {
public:
    Data<unsigned> d_assemblingRate{this, "assemblingRate", 1,
                                    "refactorise the PCG's preconditioner every this many Newton solves",
                                    rules::positive<unsigned>()};

    PreconditionedMatrixFreeSystem() { addAlias(d_assemblingRate, "update_step"); }
};

} // namespace flexgraph
