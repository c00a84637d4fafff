#include "framework/mechanics/MappedForceField.h"

#include <algorithm>

namespace flexgraph {

MappedEvaluation::MappedEvaluation(const ForceField& inner, const MappedSpace& space)
    : inner_(inner)
    , space_(space)
    , chain_(space.chainOf(inner.states())) {
    for (int k : chain_)
        geometric_ = geometric_ || space.mappings()[static_cast<std::size_t>(k)]->hasGeometricStiffness();
}

MappedSpace::Workspace& MappedEvaluation::extended(const Configuration& q) const {
    MappedSpace::Workspace& ws = space_.workspace();
    space_.extend(q, chain_, ws);
    return ws;
}

void MappedEvaluation::addIndependentPart(const MappedSpace::Workspace& ws, DofVector& f) const {
    f.head(space_.independentDofCount()) += ws.f.head(space_.independentDofCount());
}

double MappedEvaluation::energy(const Configuration& q) const {
    return inner_.energy(extended(q).q);
}

void MappedEvaluation::addForce(const Configuration& q, DofVector& f) const {
    MappedSpace::Workspace& ws = extended(q);
    space_.clearForces(chain_, ws);
    inner_.addForce(ws.q, ws.f);
    space_.pullBack(chain_, ws);
    addIndependentPart(ws, f);
}

double MappedEvaluation::energyAndForce(const Configuration& q, DofVector& f) const {
    MappedSpace::Workspace& ws = extended(q);
    space_.clearForces(chain_, ws);
    const double e = inner_.energyAndForce(ws.q, ws.f);
    space_.pullBack(chain_, ws);
    addIndependentPart(ws, f);
    return e;
}

void MappedEvaluation::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    MappedSpace::Workspace& ws = extended(q);
    MappedSpace::Redirect redirect(space_, ws, K);
    if (!geometric_) {
        inner_.addStiffness(ws.q, redirect, scale);
        return;
    }
    // The geometric stiffness needs the forces at the mapped outputs.
    space_.clearForces(chain_, ws);
    inner_.addForceAndStiffness(ws.q, ws.f, redirect, scale);
    space_.pullBack(chain_, ws, &redirect, scale);
}

void MappedEvaluation::addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                            double scale) const {
    MappedSpace::Workspace& ws = extended(q);
    MappedSpace::Redirect redirect(space_, ws, K);
    space_.clearForces(chain_, ws);
    inner_.addForceAndStiffness(ws.q, ws.f, redirect, scale);
    space_.pullBack(chain_, ws, geometric_ ? &redirect : nullptr, scale);
    addIndependentPart(ws, f);
}

void MappedEvaluation::addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const {
    MappedSpace::Workspace& ws = extended(q);
    MappedSpace::Redirect redirect(space_, ws, C);
    inner_.addDamping(ws.q, redirect, scale);
}

std::string MappedEvaluation::explainInvalid(const Configuration& q) const {
    return inner_.explainInvalid(extended(q).q);
}

std::vector<const MechanicalState*> MappedEvaluation::roots() const {
    std::vector<const MechanicalState*> out;
    for (const MechanicalState* s : inner_.states())
        for (const MechanicalState* r : space_.independentRoots(*s))
            if (std::find(out.begin(), out.end(), r) == out.end())
                out.push_back(r);
    return out;
}

void MappedMass::addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const {
    MappedSpace::Workspace& ws = eval_.extended(q);
    MappedSpace::Redirect redirect(eval_.space(), ws, M);
    inner_.addMassMatrix(ws.q, redirect, scale);
}

double MappedMass::kineticEnergy(const Configuration& q, const DofVector& v) const {
    MappedSpace::Workspace& ws = eval_.extended(q);
    eval_.space().pushVelocities(v, eval_.chain(), ws);
    return inner_.kineticEnergy(ws.q, ws.v);
}

void MappedMass::addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const {
    MappedSpace::Workspace& ws = eval_.extended(q);
    eval_.space().pushVelocities(v, eval_.chain(), ws);
    eval_.space().clearForces(eval_.chain(), ws);
    inner_.addInertialForce(ws.q, ws.v, ws.f);
    eval_.space().pullBack(eval_.chain(), ws);
    eval_.addIndependentPart(ws, f);
}

std::unique_ptr<ForceField> mapForceField(const ForceField& f, const MappedSpace& space) {
    const std::vector<const MechanicalState*> states = f.states();
    if (std::none_of(states.begin(), states.end(), [&](const MechanicalState* s) { return space.isMapped(*s); }))
        return nullptr;
    if (const auto* mass = dynamic_cast<const Mass*>(&f))
        return std::make_unique<MappedMass>(*mass, space);
    return std::make_unique<MappedForceField>(f, space);
}

} // namespace flexgraph
