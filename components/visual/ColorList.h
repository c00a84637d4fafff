#pragma once
/// A colour map written as SOFA's VisualMesh colorMap is: a list of colours
/// ("#277DA1 #577590 #F94144", or names such as "blue red"), spread evenly
/// over [0, 1] (the first at 0, the last at 1) and interpolated linearly
/// between neighbours; or one name of flexgraph's maps (ColorMap.h: viridis,
/// gray). Values are the renderer's linear RGB, as VisualColor.h reads them.

#include <optional>
#include <string>
#include <vector>

#include "framework/core/Data.h"
#include "framework/render/ColorMap.h"
#include "framework/render/RenderScene.h"

namespace flexgraph {

class ColorList {
public:
    /// The map the text describes, or nullopt with `why` said.
    static std::optional<ColorList> parse(const std::string& text, std::string& why);

    /// The colour at t in [0, 1] (clamped).
    RenderColor at(double t) const;

private:
    std::vector<RenderColor> colors_; ///< a list, two or more
    std::optional<ColorMap> named_;   ///< or a named map
};

/// A Data rule: the text is a map ColorList::parse accepts.
Rule<std::string> colorListRule();

} // namespace flexgraph
