/// IdentityMapping: the output is a copy of the input, point for point (SOFA's
/// tag): a collision or visual model sharing its body's DOFs. An empty output
/// takes the input's size and rest positions. As SOFA's
/// IdentityMapping<Rigid3, Vec3>, it also maps Rigid3 frames to Vec3 points
/// at their centres (x_out = the frame's position; J = [I 0], the
/// rotation does not move a centre).

#include "components/mapping/SelectionMapping.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class IdentityMapping final : public SelectionMapping {
public:
    bool supports(StateKind in, StateKind out) const override {
        return in == out || (in == StateKind::Rigid3 && out == StateKind::Vec3);
    }
    std::string supportedTemplates() const override {
        return "Vec1d,Vec1d, Vec2d,Vec2d, Vec3d,Vec3d, Rigid3d,Rigid3d or Rigid3d,Vec3d";
    }

protected:
    std::vector<Index> select(const MechanicalState& input, const std::vector<double>*) const override {
        std::vector<Index> all(static_cast<std::size_t>(input.size()));
        for (std::size_t i = 0; i < all.size(); ++i)
            all[i] = static_cast<Index>(i);
        return all;
    }
};

const bool registered = registerComponent<IdentityMapping>(
    {.tag = "IdentityMapping",
     .description = "Maps every input point (or frame, or a frame's centre) to the output point of the same index",
     .templateName = "Vec3d,Vec3d",
     .templateAliases = {"Vec3,Vec3", "Vec1d,Vec1d", "Vec2d,Vec2d", "Rigid3d,Rigid3d", "Rigid3,Rigid3", "Rigid,Rigid",
                         "Rigid3d,Vec3d", "Rigid3,Vec3", "Rigid,Vec3"}});

} // namespace
} // namespace flexgraph
