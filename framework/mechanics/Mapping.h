#pragma once
/// A mapping: the coordinates of a child model are a function of its parent
/// state's, x_out = phi(x_in) (SOFA's Mapping<In, Out>). A body has one
/// mechanical state of independent DOFs; its visual and collision models
/// are mapped from it in child nodes.
///
/// The compiled system (MappedSpace.h) keeps the independent DOFs as the only
/// unknowns. A force field acting on a mapped state is evaluated at phi(q)
/// and pulled back: energy E(phi(q)), force J^T f, stiffness
/// J^T K J + sum_i g_i d2phi_i / dq2 (g = -f, the geometric stiffness of
/// addGeometricStiffness). A mapping provides phi (apply) and its Jacobian
/// J = dphi/dq along the DOF increments of StateTypes.h (points add; frames
/// turn by world-frame rotation vectors), as sparse rows: for each output
/// DOF, the input DOFs it depends on (jacobianPattern, fixed after init) and
/// their coefficients at a configuration (jacobianValues). J is never formed
/// as a matrix: the system applies it row by row.
///
/// A multi-mapping (SOFA's MultiMapping, e.g. SubsetMultiMapping) reads
/// several states of one kind, x_out = phi(x_in0, x_in1, ...): input lists
/// them, and its Jacobian's columns number their DOFs one input after the
/// other. Every other mapping reads one.
///
/// Scene defaults are SOFA's: input="@.." (the parent node's state) and
/// output="@." (this node's mapped state, else its one visual model). The
/// output sits in the mapping's node.

#include <string>
#include <vector>

#include "framework/core/Component.h"
#include "framework/core/MultiLink.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/MappingOutput.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

class Mapping : public Component {
public:
    MultiLink<Base> l_input{this, "input",
                            "the parent state, or a node holding one (default @..: the parent node's state); a "
                            "multi-mapping lists several",
                            "state or node"};
    Link<Base> l_output{this, "output",
                        "the mapped state or visual model, or a node holding one (default @.: this node's)",
                        "state, visual model or node"};

    /// Resolves input and output and checks their kinds; then initMapping().
    void init(InitContext& ctx) final;
    void compileInto(SystemBuilder& builder) override;

    /// The input of a single-input mapping (the first of a multi-mapping's).
    const MechanicalState& input() const { return *inputs_.front(); }
    /// Every input, in the order written.
    const std::vector<MechanicalState*>& inputs() const { return inputs_; }
    MappingOutput& output() const { return *output_; }
    /// Whether the output is a mechanical state (forces may act on it) or a visual model.
    bool outputIsMechanical() const { return outputState_ != nullptr; }
    MechanicalState* outputState() const { return outputState_; }

    /// Where the output's values sit in the system's extended vectors (set when the system is compiled).
    const StateLayout& outputLayout() const { return outputLayout_; }
    void setOutputLayout(StateLayout layout) { outputLayout_ = layout; }

    /// The output's initial coordinates, for an output that has none of its
    /// own (an empty MechanicalObject under an IdentityMapping): computed
    /// from the input's rest coordinates. Called by the output during its
    /// own init, before the mapping's init. Returns false if this mapping
    /// cannot size its output.
    virtual bool initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords);
    /// Whether this mapping writes into `out` (its output link names it, or
    /// it has none and `out` is the state of its node).
    bool writesInto(const Base& out) const;

    // Evaluation. q is the extended configuration: the input's coordinates
    // at input().layout(), the output's at outputLayout().

    /// Writes the output's coordinates from the input's.
    virtual void apply(Configuration& q) const = 0;
    /// The Jacobian's sparsity: for output DOF k (local), the input DOFs
    /// (local) of its row are inputDof[rowBegin[k] .. rowBegin[k+1]). With
    /// several inputs, input i's DOFs are numbered after those of inputs 0..i-1.
    virtual void jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const = 0;
    /// The Jacobian's coefficients at q, in the pattern's order.
    virtual void jacobianValues(const Configuration& q, double* values) const = 0;
    /// Whether jacobianValues depends on q (RigidMapping) or not (linear mappings).
    virtual bool constantJacobian() const { return true; }
    /// Linear mappings whose output point k is sum_j w_kj x_in(p_j) with the
    /// same weight for x, y and z: their rows' pattern repeats per component,
    /// which lets 3x3 blocks be mapped as blocks.
    virtual bool pointwiseLinear() const { return false; }

    /// K += scale * sum_i g_i d2 phi_i / dq_in2, with g = -f the gradient of
    /// the energy at the output (f: the force on the output, at the output's
    /// DOF offsets of the extended vector f). Entries at the input's DOFs.
    virtual void addGeometricStiffness(const Configuration& q, const DofVector& f, MatrixAccumulator& K,
                                       double scale) const {
        (void)q, (void)f, (void)K, (void)scale;
    }
    virtual bool hasGeometricStiffness() const { return false; }

protected:
    /// Whether input may list several states (a multi-mapping).
    virtual bool takesSeveralInputs() const { return false; }
    /// Computes what the mapping needs from the rest coordinates of input and
    /// output (barycentric coordinates, local coordinates). Throw ComponentError on bad input.
    virtual void initMapping(InitContext& ctx) = 0;
    /// Whether this mapping maps `in` to `out` (checked in init); the
    /// template attribute only names the pair, the linked states decide.
    virtual bool supports(StateKind in, StateKind out) const = 0;
    /// The pairs it supports, for messages: "Vec3d,Vec3d or Rigid3d,Rigid3d".
    virtual std::string supportedTemplates() const = 0;

    /// For initialOutput, which runs before this mapping's init: the input
    /// its links name (initialised first), or nullptr.
    MechanicalState* inputForSizing(InitContext& ctx) const;
    /// The same for every input; empty when one names no state.
    std::vector<MechanicalState*> inputsForSizing(InitContext& ctx) const;

    /// The output's rest coordinates, read once in initMapping.
    std::vector<double> outputRest() const;
    /// The input's rest coordinates.
    std::vector<double> inputRest() const;

private:
    MechanicalState& resolveInput(InitContext& ctx, Base* target, const std::string& path);
    void resolveInputs(InitContext& ctx);
    void resolveOutput(InitContext& ctx);

    std::vector<MechanicalState*> inputs_;
    MappingOutput* output_ = nullptr;
    MechanicalState* outputState_ = nullptr;
    StateLayout outputLayout_;
};

/// The mapping of `node` writing into `out`, or nullptr: how an output that
/// has no points of its own finds the mapping to size it (Mapping::initialOutput).
Mapping* mappingInto(const Node& node, const Base& out);

} // namespace flexgraph
