/// VisualMesh: SOFA's visual model that draws the elements of a topology one
/// by one, each shrunk toward its centre (ShrunkElements.h), at the positions
/// it follows (a link to a state's positions, m), optionally coloured by one
/// value per vertex through a colour map (ColorList.h).
///
///     <VisualMesh position="@state.position" topology="@mesh" elementSpace="0.2"
///                 vertexValues="@temperature.position" colorMap="#277DA1 #F9C74F #F94144"/>
///
/// The values are mapped from their own minimum (the map's start) to their
/// maximum (its end) in every frame, as SOFA does.

#include <algorithm>

#include "components/visual/ColorList.h"
#include "components/visual/ShrunkElements.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/StateTypes.h"
#include "framework/render/VisualModel.h"

namespace flexgraph {

namespace {

class VisualMesh final : public VisualModel {
public:
    Data<std::vector<Vec3>> d_position{
        this, "position", {}, "the vertices (m), e.g. position=\"@state.position\" to follow a state"};
    Link<Topology> l_topology{this, "topology",
                              "topology whose elements are drawn; default: the one in this node or an ancestor",
                              "Topology"};
    Data<double> d_elementSpace{this, "elementSpace", 0.15,
                                "fraction of the way each element's vertices are pulled toward its centre: 0 "
                                "draws the elements touching, 1 a point",
                                rules::inRange(0.0, 1.0)};
    Data<bool> d_lighting{this, "lighting", true, "shade the faces; false: flat colours (values read exactly)"};
    Data<std::vector<Vec1Types::Coord>> d_vertexValues{
        this,
        "vertexValues",
        {},
        "one value per vertex drawn through colorMap, e.g. a Vec1 state's positions "
        "(vertexValues=\"@temperature.position\"); empty: each element kind's own colour"};
    Data<std::string> d_colorMap{this, "colorMap", "viridis",
                                 "colours spread evenly from the values' minimum to their maximum "
                                 "('#277DA1 #F9C74F #F94144'), or a map name (viridis, gray); SOFA's default "
                                 "is its HSV map",
                                 colorListRule()};
    Data<bool> d_enable{this, "enable", true, "draw the model (false: it is not drawn)"};

    void init(InitContext& ctx) override {
        if (!d_position.isSet() && !d_position.hasLink())
            throw ComponentError("position is not given: link the vertices, e.g. position=\"@state.position\"");
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        elements_.build(topology);
        const std::size_t n = d_position.value().size();
        if (elements_.vertexCountNeeded() > n)
            throw ComponentError("the " + elements_.drawn() + " of '" + topology.path() + "' use vertex " +
                                 std::to_string(elements_.vertexCountNeeded() - 1) + " but position has " +
                                 std::to_string(n) + " vertices");
        std::string why; // the rule has checked the text
        colorMap_ = ColorList::parse(d_colorMap.value(), why);
        checkValues(n);
    }

    void draw(RenderScene& scene) const override {
        if (!d_enable.value())
            return;
        const std::vector<Vec3>& points = d_position.value();
        if (points.size() < elements_.vertexCountNeeded())
            throw ComponentError("position now has " + std::to_string(points.size()) + " vertices; the elements use " +
                                 std::to_string(elements_.vertexCountNeeded()));
        checkValues(points.size());
        elements_.draw(points, d_elementSpace.value(), vertexColors(), d_lighting.value(), scene);
    }

private:
    bool hasValues() const { return d_vertexValues.isSet() || d_vertexValues.hasLink(); }

    /// vertexValues, when given, holds one value per vertex (SOFA draws a
    /// shorter list uncoloured and ignores extra values: flexgraph refuses both).
    void checkValues(std::size_t vertexCount) const {
        if (!hasValues())
            return;
        const std::size_t m = d_vertexValues.value().size();
        if (m != vertexCount)
            throw ComponentError("vertexValues" +
                                 (d_vertexValues.hasLink() ? " (" + d_vertexValues.linkText() + ")" : std::string()) +
                                 " has " + std::to_string(m) + " values for " + std::to_string(vertexCount) +
                                 " vertices: give one per vertex");
    }

    /// The vertices' colours from their values, mapped from min to max (empty without values).
    std::vector<RenderColor> vertexColors() const {
        std::vector<RenderColor> colors;
        if (!hasValues())
            return colors;
        const std::vector<Vec1Types::Coord>& values = d_vertexValues.value();
        double lo = values.front()[0], hi = lo;
        for (const auto& v : values) {
            lo = std::min(lo, v[0]);
            hi = std::max(hi, v[0]);
        }
        colors.reserve(values.size());
        for (const auto& v : values)
            colors.push_back(colorMap_->at(normalizedScalar(v[0], lo, hi)));
        return colors;
    }

    ShrunkElements elements_;
    std::optional<ColorList> colorMap_; ///< from colorMap, at init
};

const bool registered = registerComponent<VisualMesh>(
    {.tag = "VisualMesh",
     .description = "SOFA's VisualMesh: the elements of a topology, each shrunk toward its centre, optionally "
                    "coloured by a value per vertex through a colour map"});

} // namespace
} // namespace flexgraph
