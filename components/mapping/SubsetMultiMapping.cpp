/// SubsetMultiMapping: the output gathers points of several input states,
/// x_out[k] = x_in(i_k)[p_k], with indexPairs = "i_0 p_0 i_1 p_1 ..." (SOFA's
/// tag and fields). It joins two bodies into one state that a force field,
/// a mass or a collision model then acts on as one. Inputs of one kind:
/// Vec3d to Vec3d, Rigid3d to Rigid3d, or Rigid3d to Vec3d (the frames'
/// centres). J is a selection, with no geometric stiffness. An empty output
/// takes the selected points at rest.

#include <algorithm>

#include "components/mapping/SofaMappingFlags.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/Mapping.h"

namespace flexgraph {

namespace {

class SubsetMultiMapping final : public Mapping {
public:
    Data<std::vector<Index>> d_indexPairs{
        this, "indexPairs", {}, "for each output point, its input (by its place in input) and that input's point"};

    bool initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) override {
        const std::vector<MechanicalState*> inputs = inputsForSizing(ctx);
        if (inputs.empty() || !supports(inputs.front()->kind(), kind))
            return false;
        const std::vector<Selected> selection = select(inputs);
        coords.clear();
        for (const Selected& s : selection) {
            const MechanicalState& in = *inputs[s.input];
            std::vector<double> rest(static_cast<std::size_t>(in.coordCount()));
            in.writeRestPositions(rest.data());
            const auto first = rest.begin() + coordSize(in.kind()) * s.point;
            coords.insert(coords.end(), first, first + coordSize(kind));
        }
        return true;
    }

    void apply(Configuration& q) const override {
        const int copied = coordSize(outKind_);
        double* out = q.q.data() + outputLayout().coordOffset;
        for (std::size_t k = 0; k < selection_.size(); ++k) {
            const MechanicalState& in = *inputs()[selection_[k].input];
            const double* from = q.q.data() + in.layout().coordOffset + coordSize(in.kind()) * selection_[k].point;
            std::copy(from, from + copied, out + copied * static_cast<int>(k));
        }
    }

    /// Row c of output point k: DOF c of its input point; the inputs' DOFs
    /// numbered one input after the other.
    void jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const override {
        std::vector<int> firstDof{0};
        for (const MechanicalState* in : inputs())
            firstDof.push_back(firstDof.back() + in->dofCount());
        const int inDofs = dofSize(inputs().front()->kind());
        rowBegin.clear();
        inputDof.clear();
        for (const Selected& s : selection_)
            for (int c = 0; c < dofSize(outKind_); ++c) {
                rowBegin.push_back(static_cast<int>(inputDof.size()));
                inputDof.push_back(firstDof[s.input] + inDofs * static_cast<int>(s.point) + c);
            }
        rowBegin.push_back(static_cast<int>(inputDof.size()));
    }

    void jacobianValues(const Configuration&, double* values) const override {
        std::fill(values, values + selection_.size() * static_cast<std::size_t>(dofSize(outKind_)), 1.0);
    }

    /// A point's x, y and z rows name its input's x, y and z DOFs (a frame's translation).
    bool pointwiseLinear() const override { return outKind_ == StateKind::Vec3; }

protected:
    bool takesSeveralInputs() const override { return true; }
    /// Same kinds, or frames' origins to 3-D points.
    bool supports(StateKind in, StateKind out) const override {
        return in == out || (in == StateKind::Rigid3 && out == StateKind::Vec3);
    }
    std::string supportedTemplates() const override {
        return "Vec1d,Vec1d, Vec2d,Vec2d, Vec3d,Vec3d, Rigid3d,Rigid3d or Rigid3d,Vec3d";
    }

    void initMapping(InitContext&) override {
        flags_.check(*this);
        outKind_ = output().mappedKind();
        selection_ = select(inputs());
        if (static_cast<int>(selection_.size()) != output().mappedSize())
            throw ComponentError("indexPairs selects " + std::to_string(selection_.size()) + " points but the output " +
                                 output().mappedComponent().path() + " has " + std::to_string(output().mappedSize()));
    }

private:
    struct Selected {
        std::size_t input;
        Index point;
    };

    std::vector<Selected> select(const std::vector<MechanicalState*>& inputs) const {
        const std::vector<Index>& pairs = d_indexPairs.value();
        if (pairs.empty() || pairs.size() % 2 != 0)
            throw ComponentError("indexPairs holds " + std::to_string(pairs.size()) +
                                 " numbers: it needs pairs (input, point), at least one");
        std::vector<Selected> selection;
        for (std::size_t k = 0; k < pairs.size(); k += 2) {
            requireIndexBelow(pairs[k], inputs.size(), "the input list", "input of indexPairs", "states");
            const MechanicalState& in = *inputs[pairs[k]];
            requireIndexIn(pairs[k + 1], in, "point of indexPairs");
            selection.push_back({pairs[k], pairs[k + 1]});
        }
        return selection;
    }

    SofaMappingFlags flags_{this};
    std::vector<Selected> selection_;
    StateKind outKind_ = StateKind::Vec3;
};

const bool registered = registerComponent<SubsetMultiMapping>(
    {.tag = "SubsetMultiMapping",
     .description = "Gathers points (or frames) of several input states into one: x_out[k] = x_in(i_k)[p_k]",
     .templateName = "Vec3d,Vec3d",
     .templateAliases = {"Vec3,Vec3", "Vec1d,Vec1d", "Vec2d,Vec2d", "Rigid3d,Rigid3d", "Rigid3,Rigid3", "Rigid,Rigid",
                         "Rigid3d,Vec3d", "Rigid3,Vec3", "Rigid,Vec3d"}});

} // namespace
} // namespace flexgraph
