#pragma once
/// The mapped part of a compiled system: its mappings in dependency order
/// (parents first) and the layout of their outputs in the extended vectors.
///
/// The unknowns of a system are its independent DOFs (q, of coordCount and
/// dofCount numbers). The extended vectors append the mapped outputs after
/// them: first the mechanical ones (mapped states that force fields and
/// masses act on), then the visual ones (written only when a configuration is
/// published). Force fields on mapped states read the extended configuration
/// through their state's layout, unchanged; MappedForceField.h pulls their
/// results back to the independent DOFs.
///
/// Model and data are apart, as in the rest of the system: the space is the
/// compiled model (order, layouts, the Jacobians' sparsity, built once); the
/// extended vectors and the Jacobians' values live in a Workspace, one per
/// thread (force fields are evaluated from several threads by the
/// TrajectoryOptimizer), allocated on a thread's first use and reused, so an
/// evaluation allocates nothing.

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/Mapping.h"

namespace flexgraph {

class MappedSpace {
public:
    /// The mappings in no particular order; `independent` the system's
    /// independent states, whose layouts are set. Orders the mappings, lays
    /// out their outputs and compiles the Jacobians' patterns. Throws
    /// SceneError when an input is not a state of the system, two mappings
    /// write one output, or mappings form a cycle.
    void compile(const std::vector<Mapping*>& mappings, const std::vector<MechanicalState*>& independent,
                 int coordCount, int dofCount);

    bool empty() const { return mappings_.empty(); }
    /// In dependency order: a mapping's input is independent or an earlier mapping's output.
    const std::vector<Mapping*>& mappings() const { return mappings_; }
    bool isMapped(const MechanicalState& s) const { return producer_.count(&s) != 0; }
    /// The mapping whose output `s` is; nullptr for an independent state.
    const Mapping* producerOf(const MechanicalState& s) const {
        const auto it = producer_.find(&s);
        return it == producer_.end() ? nullptr : mappings_[static_cast<std::size_t>(it->second)];
    }
    /// The independent states a mapped state depends on, through its chain
    /// (several, through a multi-mapping), each once.
    std::vector<const MechanicalState*> independentRoots(const MechanicalState& s) const;
    /// The indices (into mappings()) needed to evaluate `states`, ascending.
    std::vector<int> chainOf(const std::vector<const MechanicalState*>& states) const;

    /// The independent DOF that extended DOF `dof` copies, through selection
    /// mappings (Identity, Subset, SubsetMulti: a row of one term, 1) and
    /// chains of them; -1 when a mapping on the way combines DOFs or depends
    /// on q. An independent DOF is its own.
    int selectedDof(int dof) const;

    int independentDofCount() const { return dofCount_; }
    /// Independent plus mechanical mapped DOFs: the part of the extended
    /// vectors force fields write.
    int mechanicalDofCount() const { return mechanicalDofCount_; }

    /// The extended vectors and the Jacobians' values of one thread.
    struct Workspace {
        Configuration q;
        DofVector v, f;
        std::vector<double> jacobian; ///< one value per term of the compiled pattern
        const MappedSpace* boundTo = nullptr;
        std::uint64_t version = 0;
    };
    /// This thread's workspace, sized for this space (allocates only on a
    /// thread's first use of a space).
    Workspace& workspace() const;

    /// ws.q = [q, phi(q)] for the mappings of `chain`, and their Jacobians' values at it.
    void extend(const Configuration& q, const std::vector<int>& chain, Workspace& ws) const;
    /// Zeroes the force vector's part that `chain` writes (independent DOFs and its outputs).
    void clearForces(const std::vector<int>& chain, Workspace& ws) const;
    /// ws.f at the inputs += J^T ws.f at the outputs, children first. With
    /// K, each mapping's geometric stiffness is added first, at the forces
    /// its output received (from its own children too), through `redirect`.
    void pullBack(const std::vector<int>& chain, Workspace& ws, MatrixAccumulator* redirect = nullptr,
                  double scale = 0.0) const;
    /// ws.v = [v, J v] for the mappings of `chain`.
    void pushVelocities(const DofVector& v, const std::vector<int>& chain, Workspace& ws) const;

    /// A matrix accumulator that takes entries at extended DOFs and adds
    /// J^T K J to `target` at the independent DOFs, through chains too.
    /// 3x3 blocks of pointwise-linear mappings stay blocks.
    class Redirect final : public MatrixAccumulator {
    public:
        Redirect(const MappedSpace& space, const Workspace& ws, MatrixAccumulator& target)
            : space_(space)
            , values_(ws.jacobian.data())
            , target_(target) {}
        void add(int row, int col, double value) override;
        void addBlock(int row, int col, const Mat3& block) override;

    private:
        const MappedSpace& space_;
        const double* values_;
        MatrixAccumulator& target_;
    };

    /// Writes every output (mechanical and visual) from (q, v): after each step and at init.
    void publish(const Configuration& q, const DofVector& v) const;
    /// Every mapping's indices, for publish.
    const std::vector<int>& allMappings() const { return all_; }

private:
    void order(const std::vector<Mapping*>& mappings, const std::vector<MechanicalState*>& independent);
    void layOut(int coordCount, int dofCount);
    void compilePatterns();
    void markSelectionRows();
    void refreshJacobian(int mapping, Workspace& ws) const;
    void collectRoots(const MechanicalState& s, std::vector<const MechanicalState*>& roots) const;
    /// Where each input's DOFs start among a mapping's Jacobian columns (and their end).
    static std::vector<int> inputColumnBases(const Mapping& m);
    /// The extended DOF of a mapping's Jacobian column.
    static int extendedColumn(const Mapping& m, const std::vector<int>& bases, int column);
    /// The first term of mapped extended DOF d's row.
    int rowBegin(int dof) const { return rowBegin_[static_cast<std::size_t>(dof - dofCount_)]; }
    int rowEnd(int dof) const { return rowBegin_[static_cast<std::size_t>(dof - dofCount_ + 1)]; }

    std::vector<Mapping*> mappings_;
    std::vector<int> all_;
    std::vector<int> layoutOrder_; ///< mapping indices in the order of their outputs' layouts
    std::unordered_map<const MechanicalState*, int> producer_; ///< mapped state -> its mapping's index
    int coordCount_ = 0, dofCount_ = 0;
    int mechanicalDofCount_ = 0;
    int extendedCoordCount_ = 0, extendedDofCount_ = 0;

    // The Jacobians' rows, for every mapped extended DOF: its terms' columns
    // (extended DOFs) and, for constant Jacobians, their values.
    std::vector<int> rowBegin_;
    std::vector<int> termColumn_;
    std::vector<double> constantValues_;
    std::vector<std::uint8_t> blockRow_;     ///< 1 at the x DOF of a pointwise-linear output point
    std::vector<std::uint8_t> selectionRow_; ///< 1 where the row copies one DOF: one constant term, 1
    struct Range {
        int firstTerm = 0, endTerm = 0;
    };
    std::vector<Range> mappingTerms_;
    std::uint64_t version_ = 0;
};

} // namespace flexgraph
