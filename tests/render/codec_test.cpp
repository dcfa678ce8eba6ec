#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "render/codec.h"
#include "render/image.h"
#include "render/text.h"

namespace coniectura::render {
namespace {

// True when a shared object whose path contains `name` is mapped into this process.
bool Mapped(const std::string &name) {
    std::ifstream maps("/proc/self/maps");
    std::stringstream all;
    all << maps.rdbuf();
    return all.str().find(name) != std::string::npos;
}

// What the child process checks: nothing of OpenImageIO is mapped until the
// first image is encoded, then the codec module and OpenImageIO both are.
// Exit code: 0 when all holds, otherwise the number of the step that failed.
[[noreturn]] void LoadsOnFirstUse() {
    if (Mapped("libOpenImageIO") || Mapped("libconiectura_codec") || codec::Loaded()) {
        std::exit(1);
    }
    Image8 img(4, 3);
    img.Fill({0.5f, 0.25f, 1.0f});
    std::vector<uint8_t> png;
    if (!EncodePng(img, png).empty() || png.size() < 8) std::exit(2);
    if (!codec::Loaded() || !Mapped("libconiectura_codec") || !Mapped("libOpenImageIO")) {
        std::exit(3);
    }
    std::exit(0);
}

TEST(CodecModule, OpenImageIoIsMappedOnlyOnceAnImageIsEncoded) {
    // "threadsafe" runs the statement in a freshly started copy of this test
    // binary, so no earlier test of this process can have loaded the module.
    GTEST_FLAG_SET(death_test_style, "threadsafe");
    EXPECT_EXIT(LoadsOnFirstUse(), testing::ExitedWithCode(0), "");
}

TEST(CodecModule, EncodesAndReadsBackThroughTheModule) {
    Image8 img(5, 2);
    img.Fill({1.0f, 0.0f, 0.0f});
    std::string path = testing::TempDir() + "codec_module.png";
    ASSERT_EQ(WritePng(path, img), "");
    std::string error;
    std::optional<Image8> back = ReadImage8(path, &error);
    ASSERT_TRUE(back) << error;
    EXPECT_EQ(back->width, 5);
    EXPECT_EQ(back->height, 2);
    EXPECT_EQ(back->pixels, img.pixels);
    EXPECT_TRUE(codec::Loaded());
}

TEST(CodecModule, TextIsMeasuredThroughTheModule) {
    TextStyle style;
    glm::ivec2 size = TextSize("Atrium", style);
    EXPECT_GT(size.x, 20);
    EXPECT_GT(size.y, 5);
    EXPECT_EQ(TextSize("", style), glm::ivec2(0, 0));
}

}  // namespace
}  // namespace coniectura::render
