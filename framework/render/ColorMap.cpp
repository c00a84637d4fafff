#include "framework/render/ColorMap.h"

#include <algorithm>
#include <cmath>

namespace flexgraph {

namespace {

// matplotlib's viridis (_cm_listed.py), entries 0, 32, 64, ..., 224, 255 of its 256.
constexpr ColorMap::Stop viridis[] = {
    {0.0 / 255, 0.267004, 0.004874, 0.329415},   {32.0 / 255, 0.282623, 0.140926, 0.457517},
    {64.0 / 255, 0.229739, 0.322361, 0.545706},  {96.0 / 255, 0.172719, 0.448791, 0.557885},
    {128.0 / 255, 0.127568, 0.566949, 0.550556}, {160.0 / 255, 0.157851, 0.683765, 0.501686},
    {192.0 / 255, 0.369214, 0.788888, 0.382914}, {224.0 / 255, 0.678489, 0.863742, 0.189503},
    {255.0 / 255, 0.993248, 0.906157, 0.143936},
};

constexpr ColorMap::Stop gray[] = {{0, 0, 0, 0}, {1, 1, 1, 1}};

} // namespace

std::optional<ColorMap> ColorMap::named(std::string_view name) {
    if (name == "viridis")
        return ColorMap("viridis", viridis, std::size(viridis));
    if (name == "gray")
        return ColorMap("gray", gray, std::size(gray));
    return std::nullopt;
}

std::vector<std::string> ColorMap::names() {
    return {"viridis", "gray"};
}

std::array<double, 3> ColorMap::srgb(double t) const {
    t = std::clamp(std::isnan(t) ? 0.0 : t, 0.0, 1.0);
    std::size_t k = 1;
    while (k + 1 < count_ && stops_[k].t < t)
        ++k;
    const Stop& a = stops_[k - 1];
    const Stop& b = stops_[k];
    const double w = std::clamp((t - a.t) / (b.t - a.t), 0.0, 1.0);
    return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
}

RenderColor ColorMap::at(double t) const {
    const std::array<double, 3> c = srgb(t);
    return {static_cast<float>(std::pow(c[0], 2.2)), static_cast<float>(std::pow(c[1], 2.2)),
            static_cast<float>(std::pow(c[2], 2.2))};
}

std::array<std::uint8_t, 3> ColorMap::srgb8(double t) const {
    const std::array<double, 3> c = srgb(t);
    std::array<std::uint8_t, 3> out{};
    for (int k = 0; k < 3; ++k)
        out[k] = static_cast<std::uint8_t>(std::lround(255 * c[k]));
    return out;
}

double normalizedScalar(double value, double lo, double hi) {
    if (!(hi > lo))
        return 0;
    return std::clamp((value - lo) / (hi - lo), 0.0, 1.0);
}

} // namespace flexgraph
