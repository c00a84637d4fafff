/// SubsetMapping: output point k is input point indices[k] (SOFA's tag and
/// fields). Without indices, each output point is matched at rest to the
/// input point within `radius` of it, as SOFA does; `first`/`last` select a
/// range. An empty output takes the selected points.

#include <limits>

#include "components/mapping/SelectionMapping.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

class SubsetMapping final : public SelectionMapping {
public:
    Data<std::vector<Index>> d_indices{this, "indices", {}, "the input point of each output point"};
    Data<int> d_first{this, "first", -1, "with last, the range of input points first..last (inclusive)",
                      rules::inRange(-1, std::numeric_limits<int>::max())};
    Data<int> d_last{this, "last", -1, "the range's last input point",
                     rules::inRange(-1, std::numeric_limits<int>::max())};
    Data<double> d_radius{this, "radius", 1e-5,
                          "without indices: an output point is the input point within this distance at rest (m)",
                          rules::positive<double>()};

protected:
    std::vector<Index> select(const MechanicalState& input, const std::vector<double>* outputRest) const override {
        if (!d_indices.value().empty())
            return d_indices.value();
        if (d_first.value() >= 0 || d_last.value() >= 0)
            return range(input);
        if (outputRest == nullptr || outputRest->empty())
            throw ComponentError("give indices (or first and last), or output positions to match");
        return matched(input, *outputRest);
    }

private:
    std::vector<Index> range(const MechanicalState& input) const {
        const int first = std::max(d_first.value(), 0);
        const int last = d_last.value() < 0 ? input.size() - 1 : d_last.value();
        if (last < first || last >= input.size())
            throw ComponentError("first=" + std::to_string(first) + " last=" + std::to_string(last) +
                                 " is not a range of the " + std::to_string(input.size()) + " points of " +
                                 input.path());
        std::vector<Index> out;
        for (int i = first; i <= last; ++i)
            out.push_back(static_cast<Index>(i));
        return out;
    }

    /// Each output point to the nearest input point within the radius, at rest.
    std::vector<Index> matched(const MechanicalState& input, const std::vector<double>& outputRest) const {
        if (input.kind() != StateKind::Vec3)
            throw ComponentError("matching output points to input frames needs indices: give them");
        const std::vector<Vec3> in = input.restCenters();
        std::vector<Index> out;
        for (std::size_t k = 0; 3 * k + 2 < outputRest.size(); ++k) {
            const Vec3 p(outputRest[3 * k], outputRest[3 * k + 1], outputRest[3 * k + 2]);
            double best = std::numeric_limits<double>::infinity();
            Index found = 0;
            for (std::size_t i = 0; i < in.size(); ++i)
                if (const double d = (in[i] - p).norm(); d < best)
                    best = d, found = static_cast<Index>(i);
            if (!(best <= d_radius.value()))
                throw ComponentError("output point " + std::to_string(k) + " is " + text::formatDouble(best) +
                                     " m from the nearest input point, farther than radius=" +
                                     text::formatDouble(d_radius.value()) + ": give indices");
            out.push_back(found);
        }
        return out;
    }
};

const bool registered = registerComponent<SubsetMapping>(
    {.tag = "SubsetMapping",
     .description = "Maps chosen input points (or frames) to the output: x_out[k] = x_in[indices[k]]",
     .templateName = "Vec3d,Vec3d",
     .templateAliases = {"Vec3,Vec3", "Vec1d,Vec1d", "Vec2d,Vec2d", "Rigid3d,Rigid3d", "Rigid3,Rigid3",
                         "Rigid,Rigid"}});

} // namespace
} // namespace flexgraph
