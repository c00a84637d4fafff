#pragma once
/// The renderer's GLSL 3.30 core shaders (see Renderer.h for the shading model).

namespace flexgraph::shaders {

inline constexpr const char* vertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;
uniform mat4 view;
uniform mat4 projection;
out vec3 viewPosition;
out vec3 viewNormal;
out vec3 worldPosition;
out vec3 baseColor;
void main() {
    vec4 p = view * vec4(position, 1.0);
    viewPosition = p.xyz;
    viewNormal = mat3(view) * normal;
    worldPosition = position;
    baseColor = color;
    gl_Position = projection * p;
}
)";

inline constexpr const char* fragment = R"(#version 330 core
in vec3 viewPosition;
in vec3 viewNormal;
in vec3 worldPosition;
in vec3 baseColor;
uniform int ground;          // 1: modulate by a checkerboard in the ground's (u, v) coordinates
uniform vec3 groundOrigin;
uniform vec3 groundU;
uniform vec3 groundV;
uniform float groundCell;    // m
uniform int lit;             // 0: the vertex colour as is (colour maps read exactly)
out vec4 fragColor;

vec3 light(vec3 n, vec3 v, vec3 l, vec3 c, float strength) {
    float d = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), 48.0) : 0.0;
    return strength * (d * c + 0.25 * s * vec3(1.0));
}

void main() {
    vec3 v = normalize(-viewPosition);
    vec3 n = normalize(viewNormal);
    if (dot(n, v) < 0.0) n = -n;  // two-sided
    vec3 c = baseColor;
    if (ground == 1) {
        vec3 d = worldPosition - groundOrigin;
        float a = floor(dot(d, groundU) / groundCell) + floor(dot(d, groundV) / groundCell);
        c *= mod(a, 2.0) < 0.5 ? 1.0 : 0.9;
    }
    vec3 key = normalize(vec3(-0.45, 0.65, 0.6));
    vec3 fill = normalize(vec3(0.7, 0.1, 0.5));
    vec3 rgb = lit == 0 ? c : 0.28 * c + light(n, v, key, c, 0.75) + light(n, v, fill, c, 0.3);
    fragColor = vec4(pow(clamp(rgb, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
)";

/// The styled pipeline (Renderer.h): a surface with its own material
/// (SurfaceMaterial) or a texture. Without a material it shades as the
/// default pipeline above; texels are sRGB bytes, taken to linear light as the
/// colour maps are (to the power 2.2, the output gamma), so an unlit textured
/// surface shows the image's bytes.
inline constexpr const char* styledVertex = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 color;
layout(location = 3) in vec2 texcoord;
uniform mat4 view;
uniform mat4 projection;
out vec3 viewPosition;
out vec3 viewNormal;
out vec3 baseColor;
out vec2 uv;
void main() {
    vec4 p = view * vec4(position, 1.0);
    viewPosition = p.xyz;
    viewNormal = mat3(view) * normal;
    baseColor = color;
    uv = texcoord;
    gl_Position = projection * p;
}
)";

inline constexpr const char* styledFragment = R"(#version 330 core
in vec3 viewPosition;
in vec3 viewNormal;
in vec3 baseColor;
in vec2 uv;
uniform int lit;             // 0: the colour (times the texel) as is
uniform int textured;        // 1: the colour is multiplied by the image at uv
uniform sampler2D image;
uniform int material;        // 1: SurfaceMaterial's terms; 0: the default shading
uniform vec3 ambientColor;
uniform vec3 specularColor;
uniform vec3 emissiveColor;
uniform float shininess;
out vec4 fragColor;

vec3 light(vec3 n, vec3 v, vec3 l, vec3 c, float strength, float exponent, vec3 highlight) {
    float d = max(dot(n, l), 0.0);
    vec3 h = normalize(l + v);
    float s = d > 0.0 ? pow(max(dot(n, h), 0.0), exponent) : 0.0;
    return strength * (d * c + s * highlight);
}

void main() {
    vec3 v = normalize(-viewPosition);
    vec3 n = normalize(viewNormal);
    if (dot(n, v) < 0.0) n = -n;  // two-sided
    vec3 texel = textured == 1 ? pow(texture(image, uv).rgb, vec3(2.2)) : vec3(1.0);
    vec3 c = baseColor * texel;
    vec3 key = normalize(vec3(-0.45, 0.65, 0.6));
    vec3 fill = normalize(vec3(0.7, 0.1, 0.5));
    vec3 rgb;
    if (lit == 0)
        rgb = c;
    else if (material == 0)
        rgb = 0.28 * c + light(n, v, key, c, 0.75, 48.0, vec3(0.25)) + light(n, v, fill, c, 0.3, 48.0, vec3(0.25));
    else
        rgb = texel * (emissiveColor + 1.4 * ambientColor) +
              light(n, v, key, c, 0.75, shininess, texel * specularColor) +
              light(n, v, fill, c, 0.3, shininess, texel * specularColor);
    fragColor = vec4(pow(clamp(rgb, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);
}
)";

} // namespace flexgraph::shaders
