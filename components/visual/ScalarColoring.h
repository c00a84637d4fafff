#pragma once
/// A visual model's colour map: the attributes OglModel and BeamTubeModel
/// share to draw a scalar field through a ColorMap (framework/render) with a
/// colour bar, e.g. a FEM force field's strain energy density:
///
///     <OglModel colorField="@fem.elementEnergyDensity" colorMap="viridis" colorRange="0 5e4"
///               showColorBar="true" colorBarTitle="strain energy density" colorBarUnit="J/m³"/>
///
/// colorField holds one value per vertex, or one per element (tetrahedron,
/// beam segment), which is averaged to the vertices with weights (rest
/// volumes, rest lengths): v_i = sum_e w_e s_e / sum_e w_e over the elements
/// around vertex i. colorRange "min max" fixes the scale; empty, each frame
/// takes the field's own range (all finite values). Non-finite values (an
/// inverted element's energy) are drawn gray.
///
/// The owner declares the fields (they register with it) and calls init()
/// from its own init, so every size problem is a ComponentError before any step.

#include <span>
#include <string>
#include <utility>
#include <vector>

#include "framework/core/Base.h"
#include "framework/render/ColorMap.h"
#include "framework/render/RenderScene.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

class ScalarColoring {
public:
    /// `element`, `elements`: what the field may hold one value for besides vertices ("tetrahedron", "tetrahedra").
    ScalarColoring(Base* owner, const std::string& element, const std::string& elements);

    Data<std::vector<double>> d_field;
    Data<std::string> d_on;
    Data<std::string> d_map;
    Data<std::vector<double>> d_range;
    Data<bool> d_showBar;
    Data<std::string> d_title;
    Data<std::string> d_unit;

    /// True when colorField is set or linked.
    bool active() const { return d_field.isSet() || d_field.hasLink(); }

    /// Checks the field against `vertexCount` vertices and the elements, given
    /// by their vertices (`corners` per element, flat) and weights. Throws ComponentError.
    void init(std::size_t vertexCount, std::span<const Index> elementVertices, int corners,
              std::span<const double> weights);

    /// The field's value at each vertex now (per-element fields averaged). Throws
    /// ComponentError when the field's size changed since init.
    std::vector<double> vertexValues() const;
    /// The range for these values: colorRange, else their finite minimum and maximum
    /// (a constant field c: [c, c + max(|c|, 1)], drawn at the map's low end).
    std::pair<double, double> range(const std::vector<double>& values) const;
    /// The colour of value v in [lo, hi] (gray when v is not finite).
    RenderColor color(double v, std::pair<double, double> range) const;
    /// Adds the colour bar to the scene when showColorBar is set.
    void addBar(RenderScene& scene, std::pair<double, double> range) const;

    /// One frame's colouring: the vertex values and their range (empty when inactive).
    struct Frame {
        std::vector<double> values;
        std::pair<double, double> range;
    };
    /// The vertex values and range for this frame, with the colour bar added to
    /// `scene`; an empty frame when no field is set.
    Frame prepare(RenderScene& scene) const;

private:
    std::string elementName_, elementsName_;
    std::size_t vertexCount_ = 0, elementCount_ = 0;
    bool perElement_ = false;
    int corners_ = 0;
    std::vector<Index> elementVertices_;
    std::vector<double> weights_;
    std::optional<ColorMap> map_;
};

} // namespace flexgraph
