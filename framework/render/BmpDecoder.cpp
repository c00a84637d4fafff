#include "framework/render/BmpDecoder.h"

#include <cstdint>
#include <stdexcept>

namespace flexgraph {

namespace {

/// Little-endian fields of the headers, read within the file's bytes.
class LittleEndian {
public:
    LittleEndian(const std::string& bytes, const std::string& path)
        : bytes_(bytes)
        , path_(path) {}

    std::uint32_t u32(std::size_t at) const { return static_cast<std::uint32_t>(u16(at)) | u16(at + 2) << 16; }
    std::uint16_t u16(std::size_t at) const {
        if (at + 2 > bytes_.size())
            throw std::runtime_error(path_ + ": the BMP file ends inside its header");
        return static_cast<std::uint16_t>(byte(at) | byte(at + 1) << 8);
    }
    std::uint8_t byte(std::size_t at) const { return static_cast<std::uint8_t>(bytes_[at]); }

private:
    const std::string& bytes_;
    const std::string& path_;
};

} // namespace

bool looksLikeBmp(const std::string& bytes) {
    return bytes.size() >= 2 && bytes[0] == 'B' && bytes[1] == 'M';
}

Image decodeBmp(const std::string& bytes, const std::string& path, int maxSide) {
    const LittleEndian in(bytes, path);
    const std::uint32_t dataOffset = in.u32(10), headerSize = in.u32(14);
    if (headerSize != 40 && headerSize != 108 && headerSize != 124)
        throw std::runtime_error(path + ": a BMP with a " + std::to_string(headerSize) +
                                 "-byte header (OS/2 or unknown) is not read: convert it to PNG");
    const auto width = static_cast<std::int32_t>(in.u32(18)), height = static_cast<std::int32_t>(in.u32(22));
    const std::uint16_t planes = in.u16(26), bits = in.u16(28);
    const std::uint32_t compression = in.u32(30);
    if (planes != 1 || (bits != 24 && bits != 32) || compression != 0)
        throw std::runtime_error(path + ": a BMP of " + std::to_string(bits) + " bits per pixel" +
                                 (compression != 0 ? ", compressed" : "") +
                                 " is not read (uncompressed 24- and 32-bit ones are): convert it to PNG");
    const std::int64_t rows = height < 0 ? -static_cast<std::int64_t>(height) : height;
    if (width <= 0 || rows == 0 || width > maxSide || rows > maxSide)
        throw std::runtime_error(path + ": the image is " + std::to_string(width) + " x " + std::to_string(rows) +
                                 " px; a texture may have 1 to " + std::to_string(maxSide) + " px on a side");
    const std::size_t pixelBytes = bits / 8, rowBytes = (pixelBytes * static_cast<std::size_t>(width) + 3) / 4 * 4;
    if (dataOffset < 14 + headerSize || dataOffset + rowBytes * static_cast<std::size_t>(rows) > bytes.size())
        throw std::runtime_error(path + ": the BMP file ends before its " + std::to_string(rows) + " rows of pixels");
    Image image{width, static_cast<int>(rows), std::vector<std::uint8_t>(3 * static_cast<std::size_t>(width) * rows)};
    for (std::int64_t y = 0; y < rows; ++y) {
        const std::int64_t fileRow = height > 0 ? rows - 1 - y : y; // positive height: the bottom row first
        const std::size_t start = dataOffset + rowBytes * static_cast<std::size_t>(fileRow);
        for (std::int32_t x = 0; x < width; ++x) {
            const std::size_t p = start + pixelBytes * static_cast<std::size_t>(x);
            std::uint8_t* out = &image.rgb[3 * (static_cast<std::size_t>(y) * width + x)];
            out[0] = in.byte(p + 2); // stored blue, green, red
            out[1] = in.byte(p + 1);
            out[2] = in.byte(p);
        }
    }
    return image;
}

} // namespace flexgraph
