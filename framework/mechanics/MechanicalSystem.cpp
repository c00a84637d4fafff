#include "framework/mechanics/MechanicalSystem.h"

#include <algorithm>
#include <stdexcept>

#include "framework/core/Error.h"
#include "framework/mechanics/MappedForceField.h"

namespace flexgraph {

void MechanicalSystem::finalize() {
    separateMappedStates();
    coordCount_ = 0;
    dofCount_ = 0;
    for (MechanicalState* s : states) {
        s->setLayout({coordCount_, dofCount_, s->size()});
        coordCount_ += s->coordCount();
        dofCount_ += s->dofCount();
    }
    mappedSpace_.compile(mappings, states, coordCount_, dofCount_);
    mapComponents();
    rebuildDofMap();
    // The mappings each limiter and step-dependent part reads through.
    const auto chainOf = [&](const std::vector<const MechanicalState*>& read) {
        return mappedSpace_.empty() || read.empty() ? std::vector<int>{} : mappedSpace_.chainOf(read);
    };
    limiterChains_.clear();
    for (const StepLimiter* limiter : stepLimiters)
        limiterChains_.push_back(chainOf(limiter->limitedStates()));
    stepDependentChains_.clear();
    for (const StepDependent* part : stepDependent)
        stepDependentChains_.push_back(chainOf(part->stepStates()));
}

double MechanicalSystem::safeStepLength(const Configuration& q, const DofVector& dx, double alpha) const {
    if (stepLimiters.empty() || alpha <= 0)
        return alpha;
    retract(q, dx, alpha, stepEnd_);
    double fraction = 1;
    for (std::size_t i = 0; i < stepLimiters.size(); ++i) {
        const std::vector<int>& chain = limiterChains_[i];
        if (chain.empty()) {
            fraction = std::min(fraction, stepLimiters[i]->safeFraction(q, stepEnd_));
            continue;
        }
        // Both ends extended with the mapped positions the limiter reads.
        MappedSpace::Workspace& ws = mappedSpace_.workspace();
        mappedSpace_.extend(q, chain, ws);
        stepStartExtended_.q.assign(ws.q.q.begin(), ws.q.q.end()); // no allocation once sized
        mappedSpace_.extend(stepEnd_, chain, ws);
        fraction = std::min(fraction, stepLimiters[i]->safeFraction(stepStartExtended_, ws.q));
    }
    return alpha * fraction;
}

void MechanicalSystem::separateMappedStates() {
    std::vector<MechanicalState*> independent;
    for (MechanicalState* s : states)
        if (std::none_of(mappings.begin(), mappings.end(), [&](const Mapping* m) { return m->outputState() == s; }))
            independent.push_back(s);
    states = std::move(independent);
}

/// Force fields and masses on mapped states are listed through adapters
/// (projective constraints on them are translated in rebuildDofMap).
void MechanicalSystem::mapComponents() {
    if (mappedSpace_.empty())
        return;
    for (const ForceField*& f : forceFields) {
        std::unique_ptr<ForceField> adapter = mapForceField(*f, mappedSpace_);
        if (adapter == nullptr)
            continue;
        for (const Mass*& m : masses)
            if (m == f)
                m = static_cast<const Mass*>(adapter.get());
        f = adapter.get();
        adapters_.push_back(std::move(adapter));
    }
}

bool MechanicalSystem::actsOnMappedState(const ProjectiveConstraint& c) const {
    const std::vector<const MechanicalState*> acted = c.states();
    return std::any_of(acted.begin(), acted.end(), [&](const MechanicalState* s) { return mappedSpace_.isMapped(*s); });
}

/// A constraint on mapped states declares into a map of the extended DOFs;
/// each DOF it fixes is then fixed where it comes from, if a chain of
/// selection mappings copies it from one independent DOF. Anything else
/// (a point of a BarycentricMapping, a grasp's slaves) is refused.
void MechanicalSystem::declareThroughMappings(ProjectiveConstraint& c) {
    DofMap extended;
    extended.reset(mappedSpace_.mechanicalDofCount());
    c.declareDofs(extended);
    const auto refuse = [&](int dof, const std::string& why) {
        for (const MechanicalState* s : c.states()) {
            const StateLayout& l = s->layout();
            if (mappedSpace_.isMapped(*s) && dof >= l.dofOffset && dof < l.dofOffset + s->dofCount())
                throw SceneError(c.location(), c.path(),
                                 "acts on " + s->path() + ", a state mapped by " + mappedSpace_.producerOf(*s)->path() +
                                     ", where " + why + "; put the constraint on the state the mapping reads (" +
                                     mappedSpace_.independentRoots(*s).front()->path() + ")");
        }
        throw std::logic_error(c.path() + ": declared a DOF outside its states");
    };
    for (int d = 0; d < extended.size(); ++d) {
        if (extended.role(d) == DofMap::Role::Slave)
            refuse(d, "a grasp's points would follow the hand: only independent points can");
        if (extended.role(d) != DofMap::Role::Fixed)
            continue;
        const int source = mappedSpace_.selectedDof(d);
        if (source < 0)
            refuse(d, "a fixed point is a combination of DOFs (only Identity, Subset and SubsetMultiMapping "
                      "copy one)");
        if (dofMap_.role(source) != DofMap::Role::Fixed)
            dofMap_.fix(source);
    }
}

namespace {

/// A DofMap conflict in terms of the scene.
std::string conflictMessage(const std::string& what) {
    return "conflicting constraints on the same point (" + what +
           "): a point can be fixed or grasped by one hand, and a grasping hand cannot itself be grasped";
}

} // namespace

void MechanicalSystem::rebuildDofMap() {
    dofMap_.reset(dofCount_);
    constraintVersions_.clear();
    for (ProjectiveConstraint* c : constraints) {
        try {
            if (actsOnMappedState(*c))
                declareThroughMappings(*c);
            else
                c->declareDofs(dofMap_);
        } catch (const std::logic_error& e) {
            throw SceneError(c->location(), c->path(), conflictMessage(e.what()));
        }
        constraintVersions_.push_back(c->structureVersion());
    }
    try {
        dofMap_.seal();
    } catch (const std::logic_error& e) {
        const Component* last = constraints.back();
        throw SceneError(last->location(), last->path(), conflictMessage(e.what()));
    }
}

void MechanicalSystem::gather(Configuration& q, DofVector& v) const {
    q.q.resize(coordCount_);
    v.resize(dofCount_);
    for (const MechanicalState* s : states) {
        s->writePositions(q.q.data() + s->layout().coordOffset);
        s->writeVelocities(v.data() + s->layout().dofOffset);
    }
}

void MechanicalSystem::publish(const Configuration& q, const DofVector& v) const {
    for (MechanicalState* s : states) {
        s->readPositions(q.q.data() + s->layout().coordOffset);
        s->readVelocities(v.data() + s->layout().dofOffset);
    }
    mappedSpace_.publish(q, v);
    for (PublishListener* l : publishListeners)
        l->published(q);
}

void MechanicalSystem::restConfiguration(Configuration& q) const {
    q.q.resize(coordCount_);
    for (const MechanicalState* s : states)
        s->writeRestPositions(q.q.data() + s->layout().coordOffset);
}

namespace {

template <class Types>
void retractState(const StateLayout& l, const Configuration& q, const DofVector& dx, double alpha, Configuration& out) {
    for (int i = 0; i < l.size; ++i) {
        const auto c = q.get<Types>(l, static_cast<Index>(i));
        out.set<Types>(l, static_cast<Index>(i),
                       Types::retract(c, dx.data() + l.dofOffset + Types::dofSize * i, alpha));
    }
}

} // namespace

void MechanicalSystem::retract(const Configuration& q, const DofVector& dx, double alpha, Configuration& out) const {
    out.q.resize(q.q.size());
    for (const MechanicalState* s : states) {
        switch (s->kind()) {
        case StateKind::Vec1:
            retractState<Vec1Types>(s->layout(), q, dx, alpha, out);
            break;
        case StateKind::Vec2:
            retractState<Vec2Types>(s->layout(), q, dx, alpha, out);
            break;
        case StateKind::Vec3:
            retractState<Vec3Types>(s->layout(), q, dx, alpha, out);
            break;
        case StateKind::Rigid3:
            retractState<Rigid3Types>(s->layout(), q, dx, alpha, out);
            break;
        case StateKind::Rigid2:
            retractState<Rigid2Types>(s->layout(), q, dx, alpha, out);
            break;
        }
    }
}

void MechanicalSystem::difference(const Configuration& a, const Configuration& b, DofVector& d,
                                  std::vector<Mat3>* jacobians) const {
    d.resize(dofCount_);
    if (jacobians != nullptr)
        jacobians->clear();
    for (const MechanicalState* s : states) {
        const StateLayout& l = s->layout();
        for (int i = 0; i < l.size; ++i) {
            const auto k = static_cast<Index>(i);
            if (isAdditiveKind(s->kind())) { // points and planar frames subtract
                const int n = dofSize(s->kind()), at = l.coordOffset + n * i;
                for (int c = 0; c < n; ++c)
                    d[l.dofOffset + n * i + c] =
                        a.q[static_cast<std::size_t>(at + c)] - b.q[static_cast<std::size_t>(at + c)];
                continue;
            }
            const Rigid3 ra = a.frame(l, k), rb = b.frame(l, k);
            const Quat relative = ra.orientation * rb.orientation.conjugate();
            d.segment<3>(l.dofOffset + 6 * i) = ra.center - rb.center;
            if (jacobians == nullptr) {
                d.segment<3>(l.dofOffset + 6 * i + 3) = rotation::logMap(relative);
                continue;
            }
            Mat3 j;
            d.segment<3>(l.dofOffset + 6 * i + 3) = rotation::logMapWithInvLeftJacobian(relative, j);
            jacobians->push_back(j);
        }
    }
}

double MechanicalSystem::potentialEnergy(const Configuration& q, double loadFactor) const {
    double e = 0;
    for (const ForceField* f : forceFields) {
        const double scale = f->loadKind() == ForceField::LoadKind::External ? loadFactor : 1.0;
        if (scale != 0.0)
            e += scale * f->energy(q);
    }
    return e;
}

void MechanicalSystem::addForce(const Configuration& q, DofVector& f, double loadFactor) const {
    for (const ForceField* ff : forceFields) {
        if (ff->loadKind() == ForceField::LoadKind::External && loadFactor != 1.0) {
            if (loadFactor == 0.0)
                continue;
            // Only while the static solver steps the load: a temporary for the scaled share.
            DofVector part = DofVector::Zero(f.size());
            ff->addForce(q, part);
            f += loadFactor * part;
        } else {
            ff->addForce(q, f);
        }
    }
}

double MechanicalSystem::energyAndForce(const Configuration& q, DofVector& f) const {
    double e = 0;
    for (const ForceField* ff : forceFields)
        e += ff->energyAndForce(q, f);
    return e;
}

void MechanicalSystem::addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                            double scale) const {
    for (const ForceField* ff : forceFields)
        ff->addForceAndStiffness(q, f, K, scale);
}

double MechanicalSystem::energyForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                                 double scale) const {
    double e = 0;
    for (const ForceField* ff : forceFields)
        e += ff->energyForceAndStiffness(q, f, K, scale);
    return e;
}

void MechanicalSystem::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale,
                                    double loadFactor) const {
    for (const ForceField* f : forceFields) {
        const double s = f->loadKind() == ForceField::LoadKind::External ? scale * loadFactor : scale;
        if (s != 0.0)
            f->addStiffness(q, K, s);
    }
}

void MechanicalSystem::addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const {
    for (const ForceField* f : forceFields)
        if (f->hasDamping())
            f->addDamping(q, C, scale);
}

bool MechanicalSystem::hasDamping() const {
    return std::any_of(forceFields.begin(), forceFields.end(), [](const ForceField* f) { return f->hasDamping(); });
}

void MechanicalSystem::addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const {
    for (const Mass* m : masses)
        m->addMassMatrix(q, M, scale);
}

double MechanicalSystem::kineticEnergy(const Configuration& q, const DofVector& v) const {
    double e = 0;
    for (const Mass* m : masses)
        e += m->kineticEnergy(q, v);
    return e;
}

void MechanicalSystem::addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const {
    for (const Mass* m : masses)
        m->addInertialForce(q, v, f);
}

void MechanicalSystem::setTime(double t) {
    for (TimeDependent* part : timeDependent)
        part->setTime(t);
    for (std::size_t i = 0; i < constraints.size(); ++i)
        if (constraints[i]->structureVersion() != constraintVersions_[i]) {
            rebuildDofMap();
            return;
        }
}

void MechanicalSystem::beginStep(const Configuration& q0, double h) const {
    for (std::size_t i = 0; i < stepDependent.size(); ++i) {
        const std::vector<int>& chain = stepDependentChains_[i];
        if (chain.empty()) {
            stepDependent[i]->beginStep(q0, h);
            continue;
        }
        MappedSpace::Workspace& ws = mappedSpace_.workspace();
        mappedSpace_.extend(q0, chain, ws);
        stepDependent[i]->beginStep(ws.q, h);
    }
}

void MechanicalSystem::linearizeConstraints(const Configuration& q) const {
    if (!dofMap_.hasSlaves())
        return;
    for (const ProjectiveConstraint* c : constraints)
        c->updateCoefficients(q, dofMap_);
}

void MechanicalSystem::reduce(const Configuration& q, DofVector& g) const {
    linearizeConstraints(q);
    dofMap_.reduce(g);
}

void MechanicalSystem::expand(const Configuration& q, DofVector& dx) const {
    linearizeConstraints(q);
    dofMap_.expand(dx);
}

void MechanicalSystem::zeroFixed(DofVector& v) const {
    for (int d = 0; d < dofCount_; ++d)
        if (dofMap_.role(d) == DofMap::Role::Fixed)
            v[d] = 0.0;
}

void MechanicalSystem::enforceConstraints(Configuration& q) const {
    if (!dofMap_.hasSlaves())
        return;
    for (const ProjectiveConstraint* c : constraints)
        c->enforce(q);
}

void MechanicalSystem::addMapStiffness(const Configuration& q, const DofVector& gradient, MatrixAccumulator& H) const {
    if (!dofMap_.hasSlaves())
        return;
    for (const ProjectiveConstraint* c : constraints)
        c->addMapStiffness(q, gradient, H);
}

void MechanicalSystem::recordReactions(const Configuration& q, const DofVector& gradient) const {
    for (ProjectiveConstraint* c : constraints)
        c->recordReactions(q, gradient);
}

const MechanicalState* MechanicalSystem::stateOfDof(int dof) const {
    for (const MechanicalState* s : states)
        if (dof >= s->layout().dofOffset && dof < s->layout().dofOffset + s->dofCount())
            return s;
    return nullptr;
}

std::string MechanicalSystem::explainInvalidEnergy(const Configuration& q) const {
    std::string out;
    for (const ForceField* f : forceFields)
        if (std::string why = f->explainInvalid(q); !why.empty())
            out += (out.empty() ? "" : "; ") + f->path() + ": " + why;
    return out;
}

std::string MechanicalSystem::describeDof(int dof) const {
    const MechanicalState* s = stateOfDof(dof);
    if (s == nullptr)
        return "dof " + std::to_string(dof);
    const int local = dof - s->layout().dofOffset;
    const int per = dofSize(s->kind());
    static const char* const names[] = {"x", "y", "z", "rx", "ry", "rz"};
    return s->path() + " point " + std::to_string(local / per) + ", " + names[local % per];
}

} // namespace flexgraph
