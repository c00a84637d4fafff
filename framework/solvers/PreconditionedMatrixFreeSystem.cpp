#include "framework/solvers/PreconditionedMatrixFreeSystem.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

const bool registered = registerComponent<PreconditionedMatrixFreeSystem>(
    {.tag = "PreconditionedMatrixFreeSystem",
     .description = "The refresh rate (assemblingRate) of a PCGLinearSolver's preconditioner, as SOFA v25 sets it",
     .templateName = "GraphScattered"});

} // namespace
} // namespace flexgraph
