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

} // namespace flexgraph::shaders
