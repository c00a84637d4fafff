#pragma once
/// The mappings that copy input points: output point k is input point
/// selection[k] (IdentityMapping: all of them in order; SubsetMapping: the
/// listed ones). Points to points of the same dimension (Vec1, Vec2, Vec3)
/// and Rigid3 to Rigid3, and (IdentityMapping) Rigid3 frames to the Vec3
/// points at their centres; J is a selection (of the frames' translational
/// DOFs, for centres), with no geometric stiffness.

#include <vector>

#include "components/mapping/SofaMappingFlags.h"
#include "framework/mechanics/Mapping.h"

namespace flexgraph {

class SelectionMapping : public Mapping {
public:
    void apply(Configuration& q) const override;
    void jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const override;
    void jacobianValues(const Configuration& q, double* values) const override;
    bool pointwiseLinear() const override { return inKind_ == StateKind::Vec3 && outKind_ == StateKind::Vec3; }

    bool supports(StateKind in, StateKind out) const override { return in == out; }
    std::string supportedTemplates() const override {
        return "Vec1d,Vec1d, Vec2d,Vec2d, Vec3d,Vec3d or Rigid3d,Rigid3d";
    }

    /// Sizes an empty output: the selected input points at rest.
    bool initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) override;

protected:
    /// The selection, from the input (and the output's rest coordinates when
    /// it has some, for SubsetMapping's matching). Throw ComponentError on bad input.
    virtual std::vector<Index> select(const MechanicalState& input, const std::vector<double>* outputRest) const = 0;
    void initMapping(InitContext& ctx) override;

private:
    SofaMappingFlags flags_{this};
    std::vector<Index> selection_;
    StateKind inKind_ = StateKind::Vec3, outKind_ = StateKind::Vec3;
};

} // namespace flexgraph
