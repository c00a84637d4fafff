// Texture files (framework/render/TextureFile.h): every PNG colour type a
// texture may come in decodes to the same 8-bit RGB pixels, and bad files are
// refused with a message naming the file and what is wrong.
//
// The 2 x 2 files of tests/data/render/texture/ hold, rows from the top,
// (10 20 30) (40 50 60) / (70 80 90) (200 210 220): RGB 8 and 16 bits,
// RGBA (alpha 128, dropped), a palette of 8 and of 2 bits per index; the
// grey ones hold 10 40 / 70 200; the BMPs of 24 bits (bottom-up) and 32 bits (top-down) hold the colours
// too. corrupt_idat.png has a byte of its compressed data flipped; palette8.bmp, rle8.bmp and cut.bmp are
// BMPs not read (a palette, compression, rows missing).

#include <filesystem>

#include <gtest/gtest.h>

#include "framework/render/TextureFile.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const std::string folder = std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/render/texture/";

std::vector<std::uint8_t> rgbOf(const std::vector<std::array<std::uint8_t, 3>>& pixels) {
    std::vector<std::uint8_t> out;
    for (const auto& p : pixels)
        out.insert(out.end(), p.begin(), p.end());
    return out;
}

TEST(TextureFile, EveryColourTypeGivesTheSameRgbPixels) {
    const std::vector<std::uint8_t> colour = rgbOf({{10, 20, 30}, {40, 50, 60}, {70, 80, 90}, {200, 210, 220}});
    for (const char* name :
         {"rgb8.png", "rgba8.png", "rgb16.png", "palette8.png", "palette2.png", "rgb24.bmp", "rgb32_top_down.bmp"}) {
        SCOPED_TRACE(name);
        const Image image = readTextureFile(folder + name);
        EXPECT_EQ(image.width, 2);
        EXPECT_EQ(image.height, 2);
        EXPECT_EQ(image.rgb, colour);
    }
    const std::vector<std::uint8_t> grey = rgbOf({{10, 10, 10}, {40, 40, 40}, {70, 70, 70}, {200, 200, 200}});
    for (const char* name : {"gray8.png", "gray_alpha8.png"}) {
        SCOPED_TRACE(name);
        EXPECT_EQ(readTextureFile(folder + name).rgb, grey);
    }
}

void expectRefused(const std::string& path, const std::string& fragment, int maxSide = maxTextureSide) {
    try {
        (void)readTextureFile(path, maxSide);
        ADD_FAILURE() << path << " was read";
    } catch (const std::runtime_error& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what; // the message starts with the file
        EXPECT_NE(what.find(fragment), std::string::npos) << what;
    }
}

TEST(TextureFile, BadFilesAreRefusedWithTheirReason) {
    expectRefused(folder + "corrupt_idat.png",
                  "not a readable PNG (IDAT: "); // then libpng and zlib say why
    expectRefused(folder + "no_such.png", "no such texture file");
    expectRefused(folder, "not a regular file");
    expectRefused(folder + "../../meshes/two_tets.vtk", "neither a PNG nor a BMP file");
    expectRefused(folder + "palette8.bmp", "a BMP of 8 bits per pixel is not read");
    expectRefused(folder + "rle8.bmp", "a BMP of 8 bits per pixel, compressed is not read");
    expectRefused(folder + "cut.bmp", "the BMP file ends before its 2 rows of pixels");
    expectRefused(folder + "rgb24.bmp", "the image is 2 x 2 px; a texture may have 1 to 1 px on a side", 1);
    // The bound on the image's side is checked from the header.
    expectRefused(folder + "rgb8.png", "the image is 2 x 2 px; a texture may have at most 1 px on a side", 1);
    // A file cut inside its data.
    const std::string dir = test::temporaryFolder("texture-cut");
    const std::string whole = test::readFile(folder + "rgb8.png");
    test::writeFile(dir + "/cut.png", whole.substr(0, whole.size() - 20));
    expectRefused(dir + "/cut.png", "not a readable PNG");
    std::filesystem::remove_all(dir);
}

} // namespace
} // namespace flexgraph
