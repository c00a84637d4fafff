#pragma once
/// Colour bars drawn over a rendered frame (2D, after the 3D pass): a
/// vertical strip of the map's gradient, bottom = min, with a dark border,
/// ticks at round values (1, 2 or 5 times a power of ten; 4 to 10 intervals) and
/// their labels to its right, and the caption "title (unit)" above it, on a
/// pale panel. Sizes follow the frame's height (the strip is 45 % of it).
/// Labels are scaled by an SI prefix on the unit when the values reach 10^4
/// or stay below 10^-2 (0 to 40000 J/m³ reads 0 ... 40 kJ/m³).
///
/// Text is rasterised by FreeType from DejaVu Sans (fonts-dejavu-core), in
/// 8-bit coverage blended with integer arithmetic, so the same frame gives
/// the same bytes.

#include <memory>
#include <string>
#include <vector>

#include "framework/render/Image.h"
#include "framework/render/RenderScene.h"

namespace flexgraph {

/// The ticks of [lo, hi] and their labels, the unit with its prefix.
struct ColorBarTicks {
    std::vector<double> values; ///< in [lo, hi], increasing
    std::vector<std::string> labels;
    std::string unit; ///< the unit with the SI prefix the labels use ("kJ/m³"; "×10³" without a unit)
};
ColorBarTicks colorBarTicks(double lo, double hi, const std::string& unit);

class ColorBarPainter {
public:
    /// Loads the font; throws std::runtime_error when FreeType cannot.
    ColorBarPainter();
    ~ColorBarPainter();
    ColorBarPainter(const ColorBarPainter&) = delete;
    ColorBarPainter& operator=(const ColorBarPainter&) = delete;

    /// Draws the bars at the right edge of `image`, the first rightmost. Throws
    /// std::invalid_argument for an unknown map or a range with max <= min.
    void paint(Image& image, const std::vector<ColorBar>& bars);

    /// Where the last paint() put each bar's gradient strip (pixels, inclusive), for tests.
    struct Box {
        int x0, y0, x1, y1;
    };
    const std::vector<Box>& strips() const { return strips_; }

private:
    struct Font;
    std::unique_ptr<Font> font_;
    std::vector<Box> strips_;
};

} // namespace flexgraph
