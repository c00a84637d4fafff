#pragma once
/// Colour maps for scalar fields drawn on surfaces: a table of sRGB control
/// points (published values) with linear interpolation between them.
///
///   viridis  the perceptually uniform map of matplotlib (van der Walt and
///            Smith, 2015), its entries 0, 32, ..., 224 and 255 of 256;
///   gray     black to white.
///
/// at(t) gives the renderer's linear RGB (the sRGB value to the power 2.2,
/// the renderer's output gamma), so an unlit surface shows the map's sRGB
/// value exactly; srgb8(t) gives the bytes a 2D overlay (the colour bar) writes.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "framework/render/RenderScene.h"

namespace flexgraph {

class ColorMap {
public:
    struct Stop {
        double t;       ///< position in [0, 1], increasing
        double r, g, b; ///< sRGB in [0, 1]
    };

    /// The map named `name`, or nullopt.
    static std::optional<ColorMap> named(std::string_view name);
    /// Every name named() accepts.
    static std::vector<std::string> names();

    const std::string& name() const { return name_; }
    /// sRGB at t (clamped to [0, 1]).
    std::array<double, 3> srgb(double t) const;
    /// The renderer's linear RGB at t.
    RenderColor at(double t) const;
    /// sRGB bytes at t.
    std::array<std::uint8_t, 3> srgb8(double t) const;

private:
    ColorMap(std::string name, const Stop* stops, std::size_t count)
        : name_(std::move(name))
        , stops_(stops)
        , count_(count) {}

    std::string name_;
    const Stop* stops_;
    std::size_t count_;
};

/// Where `value` falls in [lo, hi], clamped to [0, 1] (0 when hi <= lo).
double normalizedScalar(double value, double lo, double hi);

} // namespace flexgraph
