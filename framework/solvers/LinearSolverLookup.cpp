#include "framework/solvers/LinearSolverLookup.h"

#include <algorithm>
#include <vector>

#include "framework/core/Node.h"
#include "framework/solvers/PCGLinearSolver.h"
#include "framework/solvers/Preconditioner.h"

namespace flexgraph {

namespace {

/// The linear solvers of node n that no PCGLinearSolver of n uses as its
/// preconditioner. Each PCG is initialised first, so that its link is bound.
std::vector<LinearSolver*> candidatesIn(InitContext& ctx, const Node& n, const Component& self) {
    std::vector<LinearSolver*> all;
    for (const auto& c : n.components())
        if (auto* s = dynamic_cast<LinearSolver*>(c.get()))
            all.push_back(s);
    std::vector<const LinearSolver*> used;
    for (LinearSolver* s : all)
        if (auto* pcg = dynamic_cast<PCGLinearSolver*>(s); pcg != nullptr && pcg != &self) {
            ctx.require(*pcg);
            if (pcg->l_preconditioner.get() != nullptr)
                used.push_back(pcg->l_preconditioner.get());
        }
    std::erase_if(all, [&](LinearSolver* s) { return std::find(used.begin(), used.end(), s) != used.end(); });
    return all;
}

std::string names(const std::vector<LinearSolver*>& solvers) {
    std::string text;
    for (const LinearSolver* s : solvers)
        text += (text.empty() ? "" : ", ") + s->name();
    return text;
}

LinearSolver* findLinearSolver(InitContext& ctx, const Component& self) {
    for (const Node* n = self.node(); n != nullptr; n = n->parent()) {
        const std::vector<LinearSolver*> found = candidatesIn(ctx, *n, self);
        if (found.size() > 1)
            throw ComponentError("node " + n->path() + " has more than one linear solver (" + names(found) +
                                 "); choose one with a link");
        if (found.size() == 1)
            return found.front();
    }
    return nullptr;
}

} // namespace

LinearSolver& resolveLinearSolver(InitContext& ctx, const Component& self, const Link<LinearSolver>& link) {
    LinearSolver* target = link.get();
    if (target == nullptr)
        target = findLinearSolver(ctx, self);
    if (target == nullptr)
        throw ComponentError("no linear solver found in node " + self.node()->path() +
                             " or its ancestors; add one or set '" + link.name() + "'");
    if (dynamic_cast<Preconditioner*>(target) != nullptr)
        throw ComponentError(target->path() + " (" + target->tag() +
                             ") only approximates A^-1: name it in a PCGLinearSolver's 'preconditioner' "
                             "and let the PCG solve the Newton steps");
    ctx.require(*target);
    return *target;
}

} // namespace flexgraph
