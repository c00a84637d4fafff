#pragma once
/// Windows bitmaps (.bmp), the format of most of SOFA's example textures:
/// uncompressed (BI_RGB) 24- and 32-bit images with a BITMAPINFOHEADER or its
/// V4/V5 extensions, rows bottom-up (positive height) or top-down. Palettes,
/// 16-bit pixels and compression are refused with a message asking for a PNG.
///
/// Written here, not taken from a library: the Debian libraries that read BMP
/// either say they are not for untrusted files (stb_image) or bring a large
/// stack for one format (gdk-pixbuf, ImageMagick), and the subset SOFA's files
/// use is a fixed header and raw rows, checked here against the file's size.

#include <string>

#include "framework/render/Image.h"

namespace flexgraph {

/// True when `bytes` start as a BMP file does ("BM").
bool looksLikeBmp(const std::string& bytes);

/// Decodes a BMP file's bytes to 8-bit RGB (rows from the top); throws
/// std::runtime_error("PATH: what is wrong") for what it does not read, a
/// header or pixel rows past the end of the file, or a side over `maxSide`.
Image decodeBmp(const std::string& bytes, const std::string& path, int maxSide);

} // namespace flexgraph
