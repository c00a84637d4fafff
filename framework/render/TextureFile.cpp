#include "framework/render/TextureFile.h"

#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <png.h>
#include <stdexcept>

#include "framework/render/BmpDecoder.h"

namespace flexgraph {

namespace {

constexpr std::uintmax_t maxFileBytes = 256u << 20;

/// libpng reports through these; the message is kept for ours.
struct ReadState {
    const std::string* bytes;
    std::size_t offset = 0;
    char message[256] = {};
};

void onError(png_structp png, png_const_charp message) {
    auto* state = static_cast<ReadState*>(png_get_error_ptr(png));
    std::snprintf(state->message, sizeof state->message, "%s", message);
    png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {
    // Warnings (e.g. a bad ancillary chunk) leave a readable image: libpng goes on.
}

void readBytes(png_structp png, png_bytep data, png_size_t length) {
    auto* state = static_cast<ReadState*>(png_get_io_ptr(png));
    if (state->offset + length > state->bytes->size())
        png_error(png, "the file ends before the image does");
    std::memcpy(data, state->bytes->data() + state->offset, length);
    state->offset += length;
}

std::string readWholeFile(const std::string& path) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(path, ec);
    if (!fs::exists(status))
        throw std::runtime_error(path + ": no such texture file");
    if (!fs::is_regular_file(status))
        throw std::runtime_error(path + ": not a regular file");
    const std::uintmax_t size = fs::file_size(path, ec);
    if (ec || size > maxFileBytes)
        throw std::runtime_error(path + ": larger than the 256 MiB accepted for a texture");
    std::ifstream in(path, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in && !in.eof())
        throw std::runtime_error(path + ": cannot be read");
    return bytes;
}

/// Rows of 8-bit RGB, whatever the file's colour type and depth.
void requestRgb8(png_structp png, png_infop info) {
    const int colorType = png_get_color_type(png, info);
    if (png_get_bit_depth(png, info) == 16)
        png_set_strip_16(png);
    if (colorType == PNG_COLOR_TYPE_PALETTE)
        png_set_palette_to_rgb(png);
    if (colorType == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8)
        png_set_expand_gray_1_2_4_to_8(png);
    if (colorType == PNG_COLOR_TYPE_GRAY || colorType == PNG_COLOR_TYPE_GRAY_ALPHA)
        png_set_gray_to_rgb(png);
    png_set_strip_alpha(png);
    png_set_packing(png);
    png_set_interlace_handling(png);
    png_read_update_info(png, info);
}

/// The PNG file's bytes as 8-bit RGB.
Image decodePngTexture(const std::string& bytes, const std::string& path, int maxSide) {
    ReadState state{&bytes};
    png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onError, onWarning);
    png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
    if (info == nullptr) {
        png_destroy_read_struct(&png, nullptr, nullptr);
        throw std::runtime_error(path + ": libpng could not allocate");
    }
    Image image;
    std::vector<png_bytep> rows;
    if (setjmp(png_jmpbuf(png))) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw std::runtime_error(path + ": not a readable PNG (" + state.message + ")");
    }
    png_set_read_fn(png, &state, readBytes);
    png_read_info(png, info); // the header only: nothing the size of the image is allocated yet
    const png_uint_32 width = png_get_image_width(png, info), height = png_get_image_height(png, info);
    if (width > static_cast<png_uint_32>(maxSide) || height > static_cast<png_uint_32>(maxSide)) {
        png_destroy_read_struct(&png, &info, nullptr);
        throw std::runtime_error(path + ": the image is " + std::to_string(width) + " x " + std::to_string(height) +
                                 " px; a texture may have at most " + std::to_string(maxSide) + " px on a side");
    }
    requestRgb8(png, info);
    image.width = static_cast<int>(width);
    image.height = static_cast<int>(height);
    if (png_get_rowbytes(png, info) != 3 * static_cast<std::size_t>(image.width))
        png_error(png, "unexpected row layout after conversion to 8-bit RGB");
    image.rgb.resize(3 * static_cast<std::size_t>(image.width) * image.height);
    rows.resize(static_cast<std::size_t>(image.height));
    for (int y = 0; y < image.height; ++y)
        rows[y] = &image.rgb[3 * static_cast<std::size_t>(y) * image.width];
    png_read_image(png, rows.data());
    png_read_end(png, nullptr);
    png_destroy_read_struct(&png, &info, nullptr);
    return image;
}

} // namespace

Image readTextureFile(const std::string& path, int maxSide) {
    const std::string bytes = readWholeFile(path);
    if (looksLikeBmp(bytes))
        return decodeBmp(bytes, path, maxSide);
    if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
        throw std::runtime_error(path + ": neither a PNG nor a BMP file (flexgraph reads these textures; convert "
                                        "others, e.g. 'convert texture.jpg texture.png')");
    return decodePngTexture(bytes, path, maxSide);
}

} // namespace flexgraph
