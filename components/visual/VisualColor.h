#pragma once
/// Colours written in scenes, as SOFA's OglModel accepts them (its RGBAColor):
///
/// * SOFA's names with SOFA's values: white, black, red (1 0 0), green (0 1 0),
///   blue (0 0 1), cyan, magenta, yellow, gray (0.5);
/// * names SOFA does not know, which flexgraph adds: grey, lightgray/lightgrey
///   and darkgray/darkgrey (CSS's 211/255 and 169/255), orange, brown, steel,
///   rubber (SOFA itself reports "Unable to decode color" for these and keeps
///   its default);
/// * "r g b [a]" with components in [0, 1];
/// * "#rgb", "#rgba", "#rrggbb", "#rrggbbaa" (hexadecimal digits, each byte /255).
///
/// The values are the renderer's linear RGB (framework/render/RenderScene.h),
/// whatever the spelling, so "#808080" is "0.502 0.502 0.502". Alpha is read
/// and returned; the renderer draws opaque surfaces (OglModel says so when a
/// scene asks for transparency).

#include <optional>
#include <string>

#include "framework/core/Data.h"
#include "framework/render/RenderScene.h"

namespace flexgraph {

struct ParsedColor {
    RenderColor rgb;
    float alpha = 1;
};

/// The colour, or nothing when the text is not one of the forms above.
std::optional<ParsedColor> parseColorWithAlpha(const std::string& text);
std::optional<RenderColor> parseColor(const std::string& text);

/// A Data rule: the text is a colour parseColor accepts.
Rule<std::string> colorRule();

/// The colour of a field checked by colorRule.
RenderColor colorOf(const Data<std::string>& field);

} // namespace flexgraph
