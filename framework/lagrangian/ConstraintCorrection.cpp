#include "framework/lagrangian/ConstraintCorrection.h"

#include "framework/lagrangian/ConstraintSolver.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

void ConstraintCorrection::compileInto(SystemBuilder& builder) {
    builder.addConstraintCorrection(*this);
}

void ConstraintSolver::compileInto(SystemBuilder& builder) {
    builder.setConstraintSolver(*this);
}

} // namespace flexgraph
