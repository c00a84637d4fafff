#include "framework/render/ColorBar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <ft2build.h>
#include <stdexcept>
#include FT_FREETYPE_H

#include "framework/render/ColorMap.h"

#ifndef FLEXGRAPH_FONT_FILE
#define FLEXGRAPH_FONT_FILE "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

namespace flexgraph {

namespace {

using Rgb = std::array<std::uint8_t, 3>;

constexpr Rgb textColor{30, 30, 30};
constexpr Rgb borderColor{60, 60, 60};

/// The code points of UTF-8 text (an invalid byte reads as '?').
std::vector<char32_t> decodeUtf8(const std::string& s) {
    std::vector<char32_t> out;
    for (std::size_t i = 0; i < s.size();) {
        const auto c = static_cast<unsigned char>(s[i]);
        const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
        if (extra < 0 || (extra > 0 && i + extra >= s.size())) {
            out.push_back(U'?');
            ++i;
            continue;
        }
        char32_t cp = extra == 0 ? c : c & (0x3F >> extra);
        for (int k = 1; k <= extra; ++k)
            cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
        out.push_back(cp);
        i += extra + 1;
    }
    return out;
}

/// out = a/255 of `over` on `under`, rounded: integer arithmetic, so the same on every machine.
void blend(Image& image, int x, int y, Rgb over, int a) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height || a <= 0)
        return;
    std::uint8_t* p = &image.rgb[3 * (static_cast<std::size_t>(y) * image.width + x)];
    for (int k = 0; k < 3; ++k)
        p[k] = static_cast<std::uint8_t>((p[k] * (255 - a) + over[k] * a + 127) / 255);
}

void fill(Image& image, int x0, int y0, int x1, int y1, Rgb c, int a = 255) {
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x)
            blend(image, x, y, c, a);
}

/// Labels for values scaled by 10^-exponent, with as many decimals as the step needs.
std::string formatTick(double v, double step) {
    const int decimals = std::max(0, -static_cast<int>(std::floor(std::log10(step) + 1e-9)));
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, std::abs(v) < 0.5 * step * 1e-6 ? 0.0 : v);
    return text;
}

std::string prefixed(int exponent, const std::string& unit) {
    static constexpr std::array<std::pair<int, const char*>, 8> prefixes{
        {{-12, "p"}, {-9, "n"}, {-6, "µ"}, {-3, "m"}, {3, "k"}, {6, "M"}, {9, "G"}, {12, "T"}}};
    if (exponent == 0)
        return unit;
    for (const auto& [e, p] : prefixes)
        if (e == exponent && !unit.empty())
            return p + unit;
    std::string power = "×10^" + std::to_string(exponent);
    return unit.empty() ? power : power + " " + unit;
}

} // namespace

ColorBarTicks colorBarTicks(double lo, double hi, const std::string& unit) {
    ColorBarTicks t;
    const double largest = std::max(std::abs(lo), std::abs(hi));
    int exponent = 0;
    if (largest >= 1e4 || (largest > 0 && largest < 1e-2))
        exponent = 3 * static_cast<int>(std::floor(std::log10(largest) / 3));
    const double scale = std::pow(10.0, -exponent);
    const double a = lo * scale, b = hi * scale;
    // The largest of 1, 2, 5 or 10 times a power of ten giving at least four intervals (four to ten).
    const double decade = std::pow(10.0, std::floor(std::log10((b - a) / 4)));
    double step = decade;
    for (double m : {10.0, 5.0, 2.0})
        if ((b - a) / (m * decade) >= 4 * (1 - 1e-9)) {
            step = m * decade;
            break;
        }
    for (long k = static_cast<long>(std::ceil(a / step - 1e-9)); k * step <= b + 1e-9 * step; ++k) {
        t.values.push_back(k * step / scale);
        t.labels.push_back(formatTick(k * step, step));
    }
    t.unit = prefixed(exponent, unit);
    return t;
}

struct ColorBarPainter::Font {
    FT_Library library = nullptr;
    FT_Face face = nullptr;
    int size = 0;

    ~Font() {
        if (face != nullptr)
            FT_Done_Face(face);
        if (library != nullptr)
            FT_Done_FreeType(library);
    }

    void setSize(int px) {
        if (px != size && FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px)) == 0)
            size = px;
    }

    int width(const std::string& text) const {
        int w = 0;
        for (char32_t c : decodeUtf8(text))
            if (FT_Load_Char(face, c, FT_LOAD_DEFAULT) == 0)
                w += static_cast<int>(face->glyph->advance.x >> 6);
        return w;
    }

    /// Draws `text` with its baseline at y, starting at x.
    void draw(Image& image, const std::string& text, int x, int y) const {
        for (char32_t c : decodeUtf8(text)) {
            if (FT_Load_Char(face, c, FT_LOAD_RENDER) != 0)
                continue;
            const FT_GlyphSlot g = face->glyph;
            const FT_Bitmap& b = g->bitmap;
            for (unsigned row = 0; row < b.rows; ++row)
                for (unsigned col = 0; col < b.width; ++col)
                    blend(image, x + g->bitmap_left + static_cast<int>(col), y - g->bitmap_top + static_cast<int>(row),
                          textColor, b.buffer[row * b.pitch + col]);
            x += static_cast<int>(g->advance.x >> 6);
        }
    }
};

ColorBarPainter::ColorBarPainter()
    : font_(std::make_unique<Font>()) {
    if (FT_Init_FreeType(&font_->library) != 0)
        throw std::runtime_error("colour bar: FreeType cannot start");
    if (FT_New_Face(font_->library, FLEXGRAPH_FONT_FILE, 0, &font_->face) != 0)
        throw std::runtime_error("colour bar: cannot load the font " FLEXGRAPH_FONT_FILE
                                 " (Debian: apt-get install fonts-dejavu-core)");
}

ColorBarPainter::~ColorBarPainter() = default;

void ColorBarPainter::paint(Image& image, const std::vector<ColorBar>& bars) {
    strips_.clear();
    const int h = image.height;
    const int px = std::max(10, static_cast<int>(std::lround(h / 45.0)));
    const int barHeight = std::max(20, static_cast<int>(std::lround(0.45 * h)));
    const int barWidth = std::max(8, static_cast<int>(std::lround(0.025 * h)));
    const int pad = px / 2, tick = std::max(3, px / 3);
    font_->setSize(px);
    int right = image.width - 1 - px;
    for (const ColorBar& bar : bars) {
        const std::optional<ColorMap> map = ColorMap::named(bar.map);
        if (!map)
            throw std::invalid_argument("colour bar: unknown colour map '" + bar.map + "'");
        if (!(bar.max > bar.min) || !std::isfinite(bar.min) || !std::isfinite(bar.max))
            throw std::invalid_argument("colour bar: the range must be finite with max > min");
        const ColorBarTicks ticks = colorBarTicks(bar.min, bar.max, bar.unit);
        std::string caption = bar.title;
        if (!ticks.unit.empty())
            caption += (caption.empty() ? "(" : " (") + ticks.unit + ")";
        int labelWidth = 0;
        for (const std::string& l : ticks.labels)
            labelWidth = std::max(labelWidth, font_->width(l));
        // The strip and its labels at the right; the caption starts over the strip, or further left if long.
        const int x0 = right - (barWidth + tick + pad + labelWidth) + 1;
        const int captionX = std::min(x0, right - font_->width(caption) + 1);
        const int top = (h - barHeight) / 2 + px, bottom = top + barHeight - 1;
        const int captionBase = top - pad - px / 3;
        fill(image, captionX - pad, captionBase - px - pad, right + pad, bottom + px / 2 + pad, {255, 255, 255}, 200);
        for (int y = top; y <= bottom; ++y) {
            const Rgb c = map->srgb8(static_cast<double>(bottom - y) / (barHeight - 1));
            fill(image, x0, y, x0 + barWidth - 1, y, c);
        }
        fill(image, x0 - 1, top - 1, x0 + barWidth, top - 1, borderColor);
        fill(image, x0 - 1, bottom + 1, x0 + barWidth, bottom + 1, borderColor);
        fill(image, x0 - 1, top, x0 - 1, bottom, borderColor);
        fill(image, x0 + barWidth, top, x0 + barWidth, bottom, borderColor);
        for (std::size_t k = 0; k < ticks.values.size(); ++k) {
            const double t = normalizedScalar(ticks.values[k], bar.min, bar.max);
            const int y = bottom - static_cast<int>(std::lround(t * (barHeight - 1)));
            fill(image, x0 + barWidth + 1, y, x0 + barWidth + tick, y, borderColor);
            font_->draw(image, ticks.labels[k], x0 + barWidth + tick + pad / 2, y + static_cast<int>(0.36 * px));
        }
        font_->draw(image, caption, captionX, captionBase);
        strips_.push_back({x0, top, x0 + barWidth - 1, bottom});
        right = captionX - 2 * px;
    }
}

} // namespace flexgraph
