#include "framework/render/Image.h"

#include <csetjmp>
#include <cstring>
#include <png.h>
#include <stdexcept>

#include "framework/io/AtomicFile.h"

namespace flexgraph {

namespace {

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
    auto* out = static_cast<std::string*>(png_get_io_ptr(png));
    out->append(reinterpret_cast<const char*>(data), length);
}

void noFlush(png_structp) {
}

struct ReadCursor {
    const std::string* bytes;
    std::size_t offset;
};

void readBytes(png_structp png, png_bytep data, png_size_t length) {
    auto* c = static_cast<ReadCursor*>(png_get_io_ptr(png));
    if (c->offset + length > c->bytes->size())
        png_error(png, "truncated PNG data");
    std::memcpy(data, c->bytes->data() + c->offset, length);
    c->offset += length;
}

} // namespace

std::string encodePng(const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height)
        throw std::runtime_error("encodePng: the image's size does not match its pixels");
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
    if (info == nullptr) {
        png_destroy_write_struct(&png, nullptr);
        throw std::runtime_error("encodePng: libpng could not allocate");
    }
    std::string out;
    std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_write_struct(&png, &info);
        throw std::runtime_error("encodePng: libpng failed");
    }
    png_set_write_fn(png, &out, appendBytes, noFlush);
    // Fast deflate with the Sub filter: ~3x faster than the defaults, files ~20 % larger (frames are mostly flat).
    png_set_compression_level(png, 2);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    for (int y = 0; y < image.height; ++y)
        rows[y] = const_cast<png_bytep>(image.pixel(0, y));
    png_set_rows(png, info, rows.data());
    png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    png_destroy_write_struct(&png, &info);
    return out;
}

Image decodePng(const std::string& bytes) {
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
    if (info == nullptr) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw std::runtime_error("decodePng: libpng could not allocate");
    }
    ReadCursor cursor{&bytes, 0};
    Image image;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw std::runtime_error("decodePng: not a readable PNG");
    }
    png_set_read_fn(png, &cursor, readBytes);
    png_read_png(png, info, PNG_TRANSFORM_STRIP_16 | PNG_TRANSFORM_PACKING | PNG_TRANSFORM_EXPAND, nullptr);
    const auto width = static_cast<int>(png_get_image_width(png, info));
    const auto height = static_cast<int>(png_get_image_height(png, info));
    const int channels = png_get_channels(png, info);
    png_bytepp rows = png_get_rows(png, info);
    image.width = width;
    image.height = height;
    image.rgb.resize(3 * static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int k = 0; k < 3; ++k)
                image.rgb[3 * (static_cast<std::size_t>(y) * width + x) + k] =
                    rows[y][channels * x + (channels >= 3 ? k : 0)];
    png_destroy_read_struct(&png, &info, nullptr);
    return image;
}

void writePng(const std::string& path, const Image& image, Durability durability) {
    writeFileAtomically(path, encodePng(image), durability);
}

} // namespace flexgraph
