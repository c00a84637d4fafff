#pragma once
/// A force field or mass acting on mapped states, seen as a function of the
/// independent DOFs: the compiled system lists these in its force fields and
/// masses in place of the components themselves, so that solvers, planners
/// and the finite-difference harness see only independent DOFs.
///
/// With x = phi(q) the chain of mappings (MappedSpace.h) and E, f, K the
/// inner component's energy, force and stiffness at x:
///   energy     E(phi(q))
///   force      J^T f
///   stiffness  J^T K J + sum_i g_i d2phi_i/dq2,  g = -f  (exact, so Newton
///              stays quadratic through nonlinear mappings)
///   mass       J^T M J, kinetic energy 1/2 (J v)^T M (J v)
/// J is applied row by row, never formed.

#include <memory>
#include <vector>

#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MappedSpace.h"

namespace flexgraph {

/// The evaluation both adapters share.
class MappedEvaluation {
public:
    MappedEvaluation(const ForceField& inner, const MappedSpace& space);

    double energy(const Configuration& q) const;
    void addForce(const Configuration& q, DofVector& f) const;
    double energyAndForce(const Configuration& q, DofVector& f) const;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const;
    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const;
    void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const;
    std::string explainInvalid(const Configuration& q) const;
    /// The independent states the inner component depends on.
    std::vector<const MechanicalState*> roots() const;

    const ForceField& inner() const { return inner_; }
    const MappedSpace& space() const { return space_; }
    const std::vector<int>& chain() const { return chain_; }
    /// ws.q for q and this chain.
    MappedSpace::Workspace& extended(const Configuration& q) const;
    /// f += the independent part of ws.f, after the pull-back.
    void addIndependentPart(const MappedSpace::Workspace& ws, DofVector& f) const;

private:
    const ForceField& inner_;
    const MappedSpace& space_;
    std::vector<int> chain_;
    bool geometric_ = false; ///< whether a mapping of the chain has geometric stiffness
};

/// The ForceField part both adapters forward to a MappedEvaluation.
template <class Interface>
class MappedTerm : public Interface {
public:
    MappedTerm(const ForceField& inner, const MappedSpace& space)
        : eval_(inner, space) {
        this->setLocation(inner.location());
    }

    double energy(const Configuration& q) const override { return eval_.energy(q); }
    void addForce(const Configuration& q, DofVector& f) const override { eval_.addForce(q, f); }
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        eval_.addStiffness(q, K, scale);
    }
    double energyAndForce(const Configuration& q, DofVector& f) const override { return eval_.energyAndForce(q, f); }
    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const override {
        eval_.addForceAndStiffness(q, f, K, scale);
    }
    std::string explainInvalid(const Configuration& q) const override { return eval_.explainInvalid(q); }
    std::vector<const MechanicalState*> states() const override { return eval_.roots(); }
    std::string path() const override { return eval_.inner().path(); }

protected:
    MappedEvaluation eval_;
};

class MappedForceField final : public MappedTerm<ForceField> {
public:
    using MappedTerm::MappedTerm;

    void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const override {
        eval_.addDamping(q, C, scale);
    }
    bool hasDamping() const override { return eval_.inner().hasDamping(); }
    LoadKind loadKind() const override { return eval_.inner().loadKind(); }

    const ForceField& inner() const { return eval_.inner(); }
};

/// A mass keeps Mass's load kind (gravity is external); its matrix is J^T M J.
class MappedMass final : public MappedTerm<Mass> {
public:
    MappedMass(const Mass& inner, const MappedSpace& space)
        : MappedTerm(inner, space)
        , inner_(inner) {}

    void addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const override;
    double kineticEnergy(const Configuration& q, const DofVector& v) const override;
    void addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const override;

private:
    const Mass& inner_;
};

/// The adapter for `f` if it acts on a mapped state of `space`, else nullptr.
std::unique_ptr<ForceField> mapForceField(const ForceField& f, const MappedSpace& space);

} // namespace flexgraph
