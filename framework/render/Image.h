#pragma once
/// An 8-bit RGB image, rows from the top, and its PNG encoding (libpng).
/// The encoding holds no time or text chunk, so equal images give equal bytes.

#include <cstdint>
#include <string>
#include <vector>

#include "framework/io/AtomicFile.h"

namespace flexgraph {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgb; ///< width * height * 3, row-major from the top row

    const std::uint8_t* pixel(int x, int y) const { return &rgb[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

/// The PNG file's bytes; throws std::runtime_error when libpng fails.
std::string encodePng(const Image& image);
/// Decodes an 8-bit RGB or RGBA PNG (tests and the film strip's checks).
Image decodePng(const std::string& bytes);

/// Writes the PNG atomically (AtomicFile): a reader never sees half a frame.
void writePng(const std::string& path, const Image& image, Durability durability = Durability::Now);

} // namespace flexgraph
