#pragma once
/// Reading a texture image from a PNG file (libpng), for visual models'
/// `texturename`. Untrusted input: a regular file of at most 256 MiB, an
/// image of at most `maxSide` pixels on each side (libpng's user limits, checked
/// before any row is allocated), any PNG colour type and bit depth (converted to
/// 8-bit RGB; alpha is dropped, since the renderer draws opaque surfaces).

#include <string>

#include "framework/render/Image.h"

namespace flexgraph {

/// The largest side accepted by default: 8192 px (llvmpipe's 2D textures go to 16384).
inline constexpr int maxTextureSide = 8192;

/// Reads `path`; throws std::runtime_error("PATH: what is wrong") when the file
/// is missing, not a regular file, not a PNG, truncated or corrupt (libpng's
/// message), or larger than `maxSide` on a side.
Image readPngTexture(const std::string& path, int maxSide = maxTextureSide);

} // namespace flexgraph
