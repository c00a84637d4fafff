#include "components/visual/ScalarColoring.h"

#include <algorithm>
#include <cmath>

namespace flexgraph {

namespace {

Rule<std::vector<double>> rangeRule() {
    return {"empty or 'min max' with min < max", [](const std::vector<double>& r) {
                if (r.empty() || (r.size() == 2 && std::isfinite(r[0]) && std::isfinite(r[1]) && r[0] < r[1]))
                    return std::string();
                if (r.size() != 2)
                    return "must be two numbers 'min max' (or empty: the field's range), not " +
                           std::to_string(r.size());
                return std::string("must have min < max (the range is inverted or empty)");
            }};
}

} // namespace

ScalarColoring::ScalarColoring(Base* owner, const std::string& elementName, const std::string& elements)
    : d_field{owner,
              "colorField",
              {},
              "scalar drawn through colorMap, one per vertex or one per " + elementName +
                  " (averaged to the vertices), e.g. colorField=\"@fem.elementEnergyDensity\"; empty: color"}
    , d_on{owner, "colorFieldOn", "auto",
           "what colorField's values belong to: vertices, elements (each " + elementName +
               ") or auto (by the field's size)",
           rules::oneOf({"auto", "vertices", "elements"})}
    , d_map{owner, "colorMap", "viridis", "the colour map of colorField", rules::oneOf(ColorMap::names())}
    , d_range{owner,
              "colorRange",
              {},
              "'min max' of colorField mapped to the map's ends (field units); empty: each "
              "frame's own range",
              rangeRule()}
    , d_showBar{owner, "showColorBar", false, "draw a colour bar of colorField at the frame's right edge"}
    , d_title{owner, "colorBarTitle", "", "the colour bar's caption, e.g. 'strain energy density'"}
    , d_unit{owner, "colorBarUnit", "", "colorField's unit, shown after the caption, e.g. 'J/m³'"}
    , elementName_(elementName)
    , elementsName_(elements) {
}

void ScalarColoring::init(std::size_t vertexCount, std::span<const Index> elementVertices, int corners,
                          std::span<const double> weights) {
    if (!active()) {
        if (d_showBar.value())
            throw ComponentError("showColorBar needs colorField: the scalar field to draw");
        return;
    }
    map_ = ColorMap::named(d_map.value());
    vertexCount_ = vertexCount;
    corners_ = corners;
    elementCount_ = corners > 0 ? elementVertices.size() / static_cast<std::size_t>(corners) : 0;
    elementVertices_.assign(elementVertices.begin(), elementVertices.end());
    weights_.assign(weights.begin(), weights.end());
    const std::size_t n = d_field.value().size();
    const std::string& on = d_on.value();
    const std::string sizes = std::to_string(vertexCount_) + " vertices or " + std::to_string(elementCount_) + " " +
                              (elementCount_ == 1 ? elementName_ : elementsName_);
    if (on == "auto" && n == vertexCount_ && n == elementCount_)
        throw ComponentError("colorField has " + std::to_string(n) + " values, as many as the " + sizes +
                             ": set colorFieldOn (vertices or elements)");
    const bool vertices = on == "vertices" || (on == "auto" && n == vertexCount_);
    const bool elements = on == "elements" || (on == "auto" && n == elementCount_ && elementCount_ > 0);
    if ((vertices && n != vertexCount_) || (elements && n != elementCount_) || (!vertices && !elements))
        throw ComponentError("colorField" + (d_field.hasLink() ? " (" + d_field.linkText() + ")" : std::string()) +
                             " has " + std::to_string(n) + " values: it needs one per vertex or per " + elementName_ +
                             " (" + sizes + ")");
    if (elements && elementCount_ == 0)
        throw ComponentError("colorFieldOn is elements but the topology has no " + elementsName_);
    perElement_ = elements;
}

std::vector<double> ScalarColoring::vertexValues() const {
    const std::vector<double>& field = d_field.value();
    const std::size_t expected = perElement_ ? elementCount_ : vertexCount_;
    if (field.size() != expected)
        throw ComponentError("colorField now has " + std::to_string(field.size()) + " values, " +
                             std::to_string(expected) + " at init");
    if (!perElement_)
        return field;
    std::vector<double> sum(vertexCount_, 0.0), weight(vertexCount_, 0.0);
    for (std::size_t e = 0; e < elementCount_; ++e)
        for (int k = 0; k < corners_; ++k) {
            const Index v = elementVertices_[e * corners_ + k];
            sum[v] += weights_[e] * field[e];
            weight[v] += weights_[e];
        }
    for (std::size_t v = 0; v < vertexCount_; ++v)
        sum[v] = weight[v] > 0 ? sum[v] / weight[v] : NAN; // a vertex of no element
    return sum;
}

std::pair<double, double> ScalarColoring::range(const std::vector<double>& values) const {
    if (!d_range.value().empty())
        return {d_range.value()[0], d_range.value()[1]};
    double lo = INFINITY, hi = -INFINITY;
    for (double v : values)
        if (std::isfinite(v)) {
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
    if (!(lo <= hi))
        return {0, 1};
    if (!(hi > lo))
        hi = lo + std::max(std::abs(lo), 1.0);
    return {lo, hi};
}

RenderColor ScalarColoring::color(double v, std::pair<double, double> range) const {
    if (!std::isfinite(v))
        return {0.5f, 0.5f, 0.5f};
    return map_->at(normalizedScalar(v, range.first, range.second));
}

void ScalarColoring::addBar(RenderScene& scene, std::pair<double, double> range) const {
    if (d_showBar.value())
        scene.colorBars.push_back({map_->name(), range.first, range.second, d_title.value(), d_unit.value()});
}

ScalarColoring::Frame ScalarColoring::prepare(RenderScene& scene) const {
    Frame frame;
    if (!active())
        return frame;
    frame.values = vertexValues();
    frame.range = range(frame.values);
    addBar(scene, frame.range);
    return frame;
}

} // namespace flexgraph
