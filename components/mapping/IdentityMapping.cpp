/// IdentityMapping: the output is a copy of the input, point for point (SOFA's
/// tag): a collision or visual model sharing its body's DOFs. An empty output
/// takes the input's size and rest positions.

#include "components/mapping/SelectionMapping.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

class IdentityMapping final : public SelectionMapping {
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
     .description = "Maps every input point (or frame) to the output point of the same index: x_out = x_in",
     .templateName = "Vec3d,Vec3d",
     .templateAliases = {"Vec3,Vec3", "Vec1d,Vec1d", "Vec2d,Vec2d", "Rigid3d,Rigid3d", "Rigid3,Rigid3",
                         "Rigid,Rigid"}});

} // namespace
} // namespace flexgraph
