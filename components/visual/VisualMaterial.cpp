#include "components/visual/VisualMaterial.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>
#include <vector>

#include "framework/core/Text.h"
#include "framework/core/ValueTraits.h"

namespace flexgraph {

namespace {

constexpr const char* example = "e.g. 'Default Diffuse 1 1 0 0 1 Ambient 1 0.2 0 0 1 Specular 0 1 0 0 1 "
                                "Emissive 0 1 0 0 1 Shininess 0 45'";

/// Reads the material's words one by one, with messages naming what was expected.
class MaterialReader {
public:
    explicit MaterialReader(const std::string& text)
        : words_(text::tokens(text)) {}

    bool done() const { return next_ >= words_.size(); }
    std::string_view peek() const { return words_[next_]; }
    std::string_view word(const std::string& what) {
        if (done())
            throw ParseError("material: missing " + what + " (" + example + ")");
        return words_[next_++];
    }
    bool flag(const std::string& entry) {
        const std::string_view w = word(entry + "'s use flag (0 or 1)");
        if (w == "0" || w == "1")
            return w == "1";
        throw ParseError("material: " + entry + "'s use flag must be 0 or 1, not " + text::quoted(w));
    }
    float number(const std::string& what, double hi) {
        const std::string_view w = word(what);
        const std::optional<double> v = text::parseDouble(w);
        if (!v || *v < 0 || *v > hi)
            throw ParseError("material: " + what + " must be a number in [0, " + text::formatDouble(hi) + "], not " +
                             text::quoted(w));
        return static_cast<float>(*v);
    }
    /// True when the remaining words start with `phrase` (consumed then).
    bool skipPhrase(std::string_view phrase) {
        const std::vector<std::string_view> p = text::tokens(phrase);
        if (words_.size() - next_ < p.size() || !std::equal(p.begin(), p.end(), words_.begin() + next_))
            return false;
        next_ += p.size();
        return true;
    }

private:
    std::vector<std::string_view> words_;
    std::size_t next_ = 0;
};

SofaMaterial::Channel readChannel(MaterialReader& in, const std::string& entry) {
    SofaMaterial::Channel c;
    c.use = in.flag(entry);
    c.color.rgb.r = in.number(entry + " red", 1);
    c.color.rgb.g = in.number(entry + " green", 1);
    c.color.rgb.b = in.number(entry + " blue", 1);
    c.color.alpha = in.number(entry + " alpha", 1);
    return c;
}

/// The channel an entry keyword names, or nullptr.
SofaMaterial::Channel* channelOf(SofaMaterial& m, const std::string& key) {
    if (key == "diffuse")
        return &m.diffuse;
    if (key == "ambient")
        return &m.ambient;
    if (key == "specular")
        return &m.specular;
    if (key == "emissive")
        return &m.emissive;
    return nullptr;
}

RenderColor usedOrBlack(const SofaMaterial::Channel& c) {
    return c.use ? c.color.rgb : RenderColor{0, 0, 0};
}

} // namespace

SofaMaterial parseMaterial(const std::string& text) {
    MaterialReader in(text);
    SofaMaterial m;
    m.name = std::string(in.word("name"));
    if (channelOf(m, text::toLower(m.name)) != nullptr || text::toLower(m.name) == "shininess")
        throw ParseError("material: the text starts with the material's name, then its entries (" +
                         std::string(example) + ")");
    std::vector<std::string> seen;
    while (!in.done()) {
        if (in.skipPhrase("No texture linked to the material") ||
            in.skipPhrase("No bump texture linked to the material"))
            continue;
        const std::string_view keyword = in.word("entry");
        const std::string key(keyword);
        // SOFA reads "Diffuse" and "diffuse", nothing else.
        static constexpr std::array<std::string_view, 5> keys = {"diffuse", "ambient", "specular", "emissive",
                                                                 "shininess"};
        const std::string lower = text::toLower(key);
        std::string capitalised = lower;
        capitalised[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(capitalised[0])));
        if (std::find(keys.begin(), keys.end(), lower) == keys.end() || (key != lower && key != capitalised))
            throw ParseError("material: unknown entry " + text::quoted(keyword) +
                             " (expected Diffuse, Ambient, Specular, Emissive or Shininess)");
        if (std::find(seen.begin(), seen.end(), lower) != seen.end())
            throw ParseError("material: " + text::quoted(keyword) + " is written twice");
        seen.push_back(lower);
        if (SofaMaterial::Channel* c = channelOf(m, lower)) {
            *c = readChannel(in, key);
        } else {
            m.useShininess = in.flag(key);
            m.shininess = in.number("Shininess exponent", 1e6);
        }
    }
    return m;
}

void SofaMaterial::setColor(const ParsedColor& c) {
    ambient.color = {{0.2f * c.rgb.r, 0.2f * c.rgb.g, 0.2f * c.rgb.b}, c.alpha};
    diffuse.color = c;
    specular.color = c;
    emissive.color = c;
}

RenderColor SofaMaterial::diffuseColor() const {
    return usedOrBlack(diffuse);
}

SurfaceMaterial SofaMaterial::shading() const {
    SurfaceMaterial s;
    s.ambient = usedOrBlack(ambient);
    s.specular = usedOrBlack(specular);
    s.emissive = usedOrBlack(emissive);
    s.shininess = std::min(useShininess ? shininess : 45.0f, 128.0f);
    if (s.shininess == 0) { // SOFA's OglModel: no highlight
        s.specular = {0, 0, 0};
        s.shininess = 1;
    }
    return s;
}

bool SofaMaterial::translucent() const {
    return diffuse.use && diffuse.color.alpha < 1;
}

Rule<std::string> materialRule() {
    return {"SOFA's material text", [](const std::string& s) {
                if (text::trim(s).empty())
                    return std::string();
                try {
                    parseMaterial(s);
                    return std::string();
                } catch (const ParseError& e) {
                    return std::string(e.what());
                }
            }};
}

} // namespace flexgraph
