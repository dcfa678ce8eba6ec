#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>

#include "core/base/file_util.h"
#include "render/image.h"
#include "render/path_tracer.h"
#include "tests/render/test_models.h"

namespace coniectura::render {
namespace {

using testmodels::TestDevice;

int ChannelIndex(const FloatImage &img, const std::string &name) {
    for (size_t i = 0; i < img.channels.size(); ++i) {
        if (img.channels[i] == name) return static_cast<int>(i);
    }
    return -1;
}

Framebuffer SmallRender() {
    geom::Model m = testmodels::SmallBuilding();
    Scene scene(TestDevice(), m);
    Environment env{Lighting{}};
    RenderOptions opt;
    opt.width = 40;
    opt.height = 30;
    opt.samplesPerPixel = 2;
    return Render(scene, FrameView(scene.ModelBoundsWorld(), View::Perspective, 40.0f / 30.0f), env,
                  opt);
}

TEST(ImageIo, ExrRoundTripKeepsChannelsAndValues) {
    std::string dir = testmodels::ScratchDir("exr");
    Framebuffer fb = SmallRender();
    FloatImage written = FramebufferChannels(fb);
    ASSERT_EQ(WriteExr(dir + "/aov.exr", written), "");
    std::string err;
    auto back = ReadFloatImage(dir + "/aov.exr", &err);
    ASSERT_TRUE(back) << err;
    EXPECT_EQ(back->width, 40);
    EXPECT_EQ(back->height, 30);
    ASSERT_EQ(back->channels.size(), 9u);
    for (const std::string &name : written.channels) {
        int w = ChannelIndex(written, name), r = ChannelIndex(*back, name);
        ASSERT_GE(r, 0) << name;
        for (size_t p = 0; p < size_t(40) * 30; ++p) {
            float a = written.data[p * 9 + w], b = back->data[p * 9 + r];
            if (std::isinf(a)) {
                EXPECT_TRUE(std::isinf(b)) << name;
            } else {
                ASSERT_EQ(a, b) << name << " at pixel " << p;  // zip is lossless, floats are 32-bit
            }
        }
    }
    bool labels = false;
    for (const auto &[k, v] : back->attributes) {
        if (k == "coniectura:labels") {
            labels = true;
            EXPECT_EQ(v, "1=Chimney;2=Door;3=Roof;4=Wall;5=Window");
        }
    }
    EXPECT_TRUE(labels);
    // Some pixels hit elements, some the sky.
    int id = ChannelIndex(*back, "elementId");
    size_t hits = 0;
    for (size_t p = 0; p < size_t(40) * 30; ++p) hits += back->data[p * 9 + id] > 0.0f;
    EXPECT_GT(hits, 50u);
    EXPECT_LT(hits, size_t(40) * 30);
}

TEST(ImageIo, PngAndJpegRoundTripAndFilesAreReproducible) {
    std::string dir = testmodels::ScratchDir("png");
    Image8 img = ToneMapImage(SmallRender());
    ASSERT_EQ(WritePng(dir + "/a.png", img), "");
    ASSERT_EQ(WritePng(dir + "/b.png", img), "");
    ASSERT_EQ(WriteExr(dir + "/a.exr", FramebufferChannels(SmallRender())), "");
    ASSERT_EQ(WriteExr(dir + "/b.exr", FramebufferChannels(SmallRender())), "");
    EXPECT_EQ(base::ReadFile(dir + "/a.png"), base::ReadFile(dir + "/b.png"));
    EXPECT_EQ(base::ReadFile(dir + "/a.exr"), base::ReadFile(dir + "/b.exr"));
    std::string bytes = *base::ReadFile(dir + "/a.png");
    EXPECT_EQ(bytes.find("OpenImageIO"), std::string::npos);  // no software name
    EXPECT_EQ(bytes.find("tIME"), std::string::npos);         // no time stamp
    std::string exr = *base::ReadFile(dir + "/a.exr");
    EXPECT_EQ(exr.find("OpenImageIO"), std::string::npos);
    // OIIO always writes the capDate attribute; it must stay empty.
    std::regex stamp("[0-9]{4}:[0-9]{2}:[0-9]{2}");
    EXPECT_FALSE(std::regex_search(exr, stamp));
    EXPECT_FALSE(std::regex_search(bytes, stamp));

    auto back = ReadImage8(dir + "/a.png");
    ASSERT_TRUE(back);
    EXPECT_EQ(back->pixels, img.pixels);  // lossless

    ASSERT_EQ(WriteJpeg(dir + "/a.jpg", img, 95), "");
    std::string jpegBytes = *base::ReadFile(dir + "/a.jpg");
    EXPECT_EQ(jpegBytes.find("OpenImageIO"), std::string::npos);
    EXPECT_FALSE(std::regex_search(jpegBytes, stamp));
    auto jpg = ReadImage8(dir + "/a.jpg");
    ASSERT_TRUE(jpg);
    ASSERT_EQ(jpg->pixels.size(), img.pixels.size());
    double err = 0.0;
    for (size_t i = 0; i < img.pixels.size(); ++i) err += std::abs(jpg->pixels[i] - img.pixels[i]);
    EXPECT_LT(err / static_cast<double>(img.pixels.size()), 10.0);  // q95 on a noisy render
}

// The report's previews: an area-filtered downscale and JPEG bytes in memory.
TEST(ImageIo, DownscaledAveragesTheCoveredPixelsAndEncodeJpegMatchesWriteJpeg) {
    Image8 img(4, 2, 3);
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 4; ++x) {
            uint8_t *p = img.At(x, y);
            p[0] = static_cast<uint8_t>(x * 60 + y * 10);  // 0 60 120 180 / 10 70 130 190
            p[1] = 200;
            p[2] = static_cast<uint8_t>(y * 100);
        }
    }
    // Within the bounds: unchanged.
    EXPECT_EQ(Downscaled(img, 4, 2).pixels, img.pixels);
    EXPECT_EQ(Downscaled(img, 100, 100).pixels, img.pixels);
    // Halved: each output pixel is the mean of a 2x2 block.
    Image8 half = Downscaled(img, 2, 10);
    ASSERT_EQ(half.width, 2);
    ASSERT_EQ(half.height, 1);
    EXPECT_EQ(half.At(0, 0)[0], 35);   // (0 + 60 + 10 + 70) / 4
    EXPECT_EQ(half.At(1, 0)[0], 155);  // (120 + 180 + 130 + 190) / 4
    EXPECT_EQ(half.At(0, 0)[1], 200);
    EXPECT_EQ(half.At(1, 0)[2], 50);
    // A third of the width: output pixels straddle source pixels by area.
    Image8 third = Downscaled(img, 3, 2);  // scale 0.75: 3 x 2 (rounded)
    ASSERT_EQ(third.width, 3);
    ASSERT_EQ(third.height, 2);
    // First output pixel covers x in [0, 4/3): 1 of pixel 0 and 1/3 of pixel 1.
    EXPECT_EQ(third.At(0, 0)[0], 15);  // (0 * 1 + 60 / 3) / (4 / 3) = 15

    Image8 render = ToneMapImage(SmallRender());
    std::vector<uint8_t> bytes;
    ASSERT_EQ(EncodeJpeg(render, bytes, 80), "");
    ASSERT_GT(bytes.size(), 4u);
    EXPECT_EQ(bytes[0], 0xFF);
    EXPECT_EQ(bytes[1], 0xD8);  // JPEG start of image
    std::string dir = testmodels::ScratchDir("jpeg_bytes");
    ASSERT_EQ(WriteJpeg(dir + "/a.jpg", render, 80), "");
    std::string file = *base::ReadFile(dir + "/a.jpg");
    EXPECT_EQ(std::string(bytes.begin(), bytes.end()), file);
}

TEST(ImageIo, FailedWritesNameTheFileAndLeaveNothing) {
    std::string dir = testmodels::ScratchDir("fail");
    Image8 img(4, 4, 3);
    std::string err = WritePng(dir + "/missing/sub/x.png", img);
    EXPECT_NE(err.find("x.png"), std::string::npos) << err;
    EXPECT_TRUE(std::filesystem::is_empty(dir));
    FloatImage bad;
    bad.width = 2, bad.height = 2, bad.channels = {"Y"};
    EXPECT_FALSE(WriteExr(dir + "/bad.exr", bad).empty());  // no data
    EXPECT_FALSE(ReadImage8(dir + "/none.png").has_value());
}

}  // namespace
}  // namespace coniectura::render
