#pragma once
/// Reading a texture image, for visual models' `texturename`: a PNG (libpng;
/// any colour type and bit depth) or an uncompressed 24- or 32-bit BMP
/// (BmpDecoder.h: most of SOFA's example textures), told apart by their first
/// bytes, converted to 8-bit RGB (alpha is dropped: the renderer draws opaque
/// surfaces). Untrusted input: a regular file of at most 256 MiB, an image of
/// at most `maxSide` pixels on each side (checked from the header, before the
/// image is allocated).

#include <string>

#include "framework/render/Image.h"

namespace flexgraph {

/// The largest side accepted by default: 8192 px (llvmpipe's 2D textures go to 16384).
inline constexpr int maxTextureSide = 8192;

/// Reads `path`; throws std::runtime_error("PATH: what is wrong") when the file
/// is missing, not a regular file, neither a PNG nor a BMP it reads, truncated
/// or corrupt (libpng's message), or larger than `maxSide` on a side.
Image readTextureFile(const std::string& path, int maxSide = maxTextureSide);

} // namespace flexgraph
