#include "render/path_tracer.h"

#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <cmath>
#include <cstring>

#include "render/color.h"
#include "render/sampling.h"
#include "tests/render/test_models.h"

namespace coniectura::render {
namespace {

using testmodels::TestDevice;

// A horizontal square of side 2·half at height y, facing up, in one colour.
geom::Model Plane(float half, float y, glm::vec4 srgb) {
    geom::Model m;
    testmodels::AddQuad(m, "Plane", "Plane", {-half, y, half}, {half, y, half}, {half, y, -half},
                        {-half, y, -half}, srgb);
    return m;
}

Camera LookDown(float height) {
    Camera cam;
    cam.projection = Projection::Orthographic;
    cam.eye = {0.0f, 10.0f, 0.0f};
    cam.target = {0.0f, 0.0f, 0.0f};
    cam.up = {0.0f, 0.0f, -1.0f};
    cam.orthoHeight = height;
    return cam;
}

// The analytic check of the issue: a Lambertian plane of albedo ρ under a
// uniform sky of radiance L (no sun, no ground) reflects exactly ρ·L in every
// direction. A cosine-sampled bounce ray from the plane always escapes, so
// each sample equals ρ·L up to float rounding: tolerance 1e-5 relative.
TEST(PathTracer, LambertianPlaneUnderUniformSkyReflectsAlbedoTimesRadiance) {
    const float srgb = 0.5f;
    const float rho = SrgbToLinear(srgb);
    geom::Model m = Plane(50.0f, 0.0f, {srgb, srgb, srgb, 1.0f});
    SceneOptions so;
    so.groundPlane = false;
    Scene scene(TestDevice(), m, so);
    ASSERT_TRUE(scene.Ok()) << scene.Error();
    Lighting light;
    light.sun = false;
    light.sky = SkyModel::Uniform;
    light.uniformRadiance = {1.0f, 0.5f, 0.25f};
    Environment env(light);
    RenderOptions opt;
    opt.width = opt.height = 32;
    opt.samplesPerPixel = 8;
    Framebuffer fb = Render(scene, LookDown(20.0f), env, opt);
    ASSERT_EQ(fb.width, 32);
    for (int y = 0; y < fb.height; ++y) {
        for (int x = 0; x < fb.width; ++x) {
            glm::vec3 c = fb.Color(x, y);
            for (int k = 0; k < 3; ++k) {
                float expected = rho * light.uniformRadiance[k];
                ASSERT_NEAR(c[k], expected, 1e-5f * expected) << x << "," << y;
            }
        }
    }
}

// A plane under the sun alone (black sky): L = ρ E cos θ / π. Sampling the
// 0.265° disk moves cos θ by up to ±0.0023 a sample (unbiased), so a pixel's
// 16-sample mean scatters by ~5e-4 relative and the image mean (4,096
// samples) by ~3e-5: tolerances 3e-3 per pixel and 3e-4 for the mean.
TEST(PathTracer, LambertianPlaneUnderSunMatchesLambertsLaw) {
    const float srgb = 0.8f;
    const float rho = SrgbToLinear(srgb);
    geom::Model m = Plane(50.0f, 0.0f, {srgb, srgb, srgb, 1.0f});
    SceneOptions so;
    so.groundPlane = false;
    Scene scene(TestDevice(), m, so);
    Lighting light;
    light.sunAngularRadiusDeg = 0.265f;  // the real sun's disk
    light.sunElevationDeg = 60.0f;
    light.sunIrradiance = 2.0f;
    light.sunColor = glm::vec3(1.0f);
    light.sky = SkyModel::Uniform;
    light.uniformRadiance = glm::vec3(0.0f);
    Environment env(light);
    RenderOptions opt;
    opt.width = opt.height = 16;
    opt.samplesPerPixel = 16;
    Framebuffer fb = Render(scene, LookDown(20.0f), env, opt);
    float expected = rho * 2.0f * std::sin(60.0f * 3.14159265f / 180.0f) / 3.14159265f;
    double mean = 0.0;
    for (int y = 0; y < fb.height; ++y) {
        for (int x = 0; x < fb.width; ++x) {
            ASSERT_NEAR(fb.Color(x, y).g, expected, 3e-3f * expected);
            mean += fb.Color(x, y).g;
        }
    }
    mean /= fb.width * fb.height;
    EXPECT_NEAR(mean, expected, 3e-4 * expected);

    light.sunAngularRadiusDeg = 0.0f;  // a delta sun: exact
    Environment delta(light);
    fb = Render(scene, LookDown(20.0f), delta, opt);
    EXPECT_NEAR(fb.Color(3, 5).g, expected, 1e-5f * expected);
}

// Images must not depend on the number of threads: the scene is built and
// rendered inside arenas of 1 and 2 threads and compared bit for bit.
TEST(PathTracer, ByteIdenticalForOneAndTwoThreads) {
    geom::Model m = testmodels::SmallBuilding();
    Environment env{Lighting{}};
    RenderOptions opt;
    opt.width = 96;
    opt.height = 80;  // not a multiple of the 16-pixel tile
    opt.samplesPerPixel = 4;
    opt.seed = 7;
    Camera cam = FrameView(ModelBounds(m), View::Perspective, 96.0f / 80.0f);
    auto renderWith = [&](int threads) {
        return testmodels::RenderInArena(m, cam, env, opt, threads);
    };
    Framebuffer one = renderWith(1), two = renderWith(2);
    ASSERT_EQ(one.color.size(), two.color.size());
    EXPECT_EQ(std::memcmp(one.color.data(), two.color.data(), one.color.size() * sizeof(float)), 0);
    EXPECT_EQ(one.labelId, two.labelId);
    EXPECT_EQ(one.elementId, two.elementId);
    std::vector<uint8_t> a, b;
    ASSERT_EQ(EncodePng(ToneMapImage(one), a), "");
    ASSERT_EQ(EncodePng(ToneMapImage(two), b), "");
    EXPECT_EQ(a, b);

    // A different seed gives different noise (the streams are really keyed).
    opt.seed = 8;
    Framebuffer other = renderWith(2);
    EXPECT_NE(std::memcmp(one.color.data(), other.color.data(), one.color.size() * sizeof(float)),
              0);
}

TEST(PathTracer, PacketAndSingleRayPathsAgreeOnAovs) {
    geom::Model m = testmodels::SmallBuilding();
    Scene scene(TestDevice(), m);
    Environment env{Lighting{}};
    RenderOptions opt;
    opt.width = opt.height = 48;
    opt.samplesPerPixel = 2;
    Camera cam = FrameView(scene.ModelBoundsWorld(), View::Front, 1.0f);
    Framebuffer packets = Render(scene, cam, env, opt);
    opt.packets = false;
    Framebuffer single = Render(scene, cam, env, opt);
    size_t differ = 0;
    for (size_t i = 0; i < packets.elementId.size(); ++i)
        differ += packets.elementId[i] != single.elementId[i];
    EXPECT_LE(differ, 2u);  // at most an edge pixel or two may round differently
}

TEST(PathTracer, AovsNameLabelsAndElements) {
    geom::Model m = testmodels::SmallBuilding();
    Scene scene(TestDevice(), m);
    ASSERT_EQ(scene.Labels(),
              (std::vector<std::string>{"Chimney", "Door", "Roof", "Wall", "Window"}));
    Environment env{Lighting{}};
    RenderOptions opt;
    opt.width = opt.height = 64;
    opt.samplesPerPixel = 1;
    Camera cam;  // explicit front elevation: 16 m tall, centred at (0, 4)
    cam.projection = Projection::Orthographic;
    cam.eye = {0.0f, 4.0f, 20.0f};
    cam.target = {0.0f, 4.0f, 0.0f};
    cam.orthoHeight = 16.0f;
    Framebuffer fb = Render(scene, cam, env, opt);
    auto pixelOf = [&](float x, float y) {  // world (x, y) on the front → pixel index
        int px = static_cast<int>((x + 8.0f) / 16.0f * 64.0f);
        int py = static_cast<int>((12.0f - y) / 16.0f * 64.0f);
        return size_t(py) * 64 + px;
    };
    size_t door = pixelOf(0.0f, 1.0f), wall = pixelOf(-2.0f, 1.0f), sky = pixelOf(-7.0f, 11.0f);
    EXPECT_EQ(fb.labelId[door], scene.LabelId("Door"));
    EXPECT_EQ(fb.elementId[door], 4u);  // the fourth leaf
    EXPECT_EQ(fb.labelId[wall], scene.LabelId("Wall"));
    EXPECT_EQ(fb.elementId[wall], 1u);
    EXPECT_NEAR(fb.depth[door], 20.0f - 3.05f, 1e-3f);
    EXPECT_NEAR(fb.normal[3 * door + 2], 1.0f, 1e-5f);
    EXPECT_EQ(fb.labelId[sky], 0u);
    EXPECT_TRUE(std::isinf(fb.depth[sky]));
}

TEST(PathTracer, SharesTheModelBuffersWhenPaddedAndCopiesOtherwise) {
    geom::Model m = testmodels::SmallBuilding();
    m.mesh.positions.shrink_to_fit();  // no room for Embree's padding: the scene copies
    Scene copied(TestDevice(), m);
    m.mesh.positions.reserve(m.mesh.positions.size() + 1);
    Scene shared(TestDevice(), m);
    const geom::Model *both[2] = {&m, &m};
    Scene two(TestDevice(), std::span<const geom::Model *const>(both, 2));
    EXPECT_TRUE(copied.Ok() && shared.Ok() && two.Ok());
    EXPECT_EQ(two.TriangleCount(), 2 * shared.TriangleCount());
    EXPECT_EQ(two.Leaves().size(), 2 * m.leaves.size());
    EXPECT_EQ(two.LeafOfPrimitive(static_cast<uint32_t>(shared.PrimitiveCount())),
              static_cast<uint32_t>(m.leaves.size()));
    EXPECT_EQ(shared.PrimitiveCount(), shared.TriangleCount());
}

// Quad pairing keeps the surfaces: the same pixels see the same elements.
TEST(PathTracer, QuadPairingHalvesPrimitivesAndKeepsTheImage) {
    geom::Model m = testmodels::SmallBuilding();
    testmodels::AddQuad(m, "Lot/Sign", "Sign", {-1, 5, 3.2f}, {1, 5, 3.2f}, {1, 5.5f, 3.2f},
                        {-1, 5.5f, 3.2f});
    m.mesh.indices.insert(m.mesh.indices.end(), {0, 1, 2});  // a lone triangle of no leaf
    SceneOptions quads;
    quads.pairQuads = true;
    Scene q(TestDevice(), m, quads), t(TestDevice(), m);
    EXPECT_EQ(q.PrimitiveCount(), (t.TriangleCount() - 1) / 2 + 1);
    EXPECT_EQ(q.LeafOfPrimitive(static_cast<uint32_t>(q.PrimitiveCount() - 1)), Scene::kNoLeaf);
    Environment env{Lighting{}};
    RenderOptions opt;
    opt.width = opt.height = 64;
    opt.samplesPerPixel = 1;
    Camera cam = FrameView(t.ModelBoundsWorld(), View::Perspective, 1.0f);
    Framebuffer a = Render(q, cam, env, opt), b = Render(t, cam, env, opt);
    size_t differ = 0;
    for (size_t i = 0; i < a.elementId.size(); ++i) differ += a.elementId[i] != b.elementId[i];
    EXPECT_LE(differ, 4u);  // edge pixels may round to the neighbour
    EXPECT_EQ(a.labelId[32 * 64 + 32], b.labelId[32 * 64 + 32]);
    EXPECT_EQ(t.Quality(), BuildQuality::Medium);
}

TEST(PathTracer, InvalidInputsGiveEmptyResultsNotCrashes) {
    geom::Model m = testmodels::SmallBuilding();
    m.mesh.indices.push_back(100000);  // out of range
    m.mesh.indices.push_back(0);
    m.mesh.indices.push_back(1);
    Scene bad(TestDevice(), m);
    EXPECT_FALSE(bad.Ok());
    Camera cam;
    cam.target = cam.eye;
    EXPECT_FALSE(ValidateCamera(cam).empty());
    Environment env{Lighting{}};
    Framebuffer fb = Render(bad, cam, env, RenderOptions{});
    EXPECT_EQ(fb.width, 0);
    geom::Model empty;
    Scene nothing(TestDevice(), empty);
    EXPECT_TRUE(nothing.Ok());
    RenderOptions opt;
    opt.width = opt.height = 8;
    fb = Render(nothing, FrameView(Bounds3{}, View::Perspective, 1.0f), env, opt);
    EXPECT_EQ(fb.width, 8);
}

// Every corner of the framed box projects inside the image, and the box
// touches the frame (within the margin) — for all four views.
TEST(Camera, FramingKeepsTheWholeBoxInView) {
    Bounds3 box{{-7.0f, 0.0f, -3.0f}, {5.0f, 9.0f, 4.0f}};
    for (View v : {View::Perspective, View::Front, View::Side, View::Top}) {
        Camera cam = FrameView(box, v, 1.5f);
        ASSERT_EQ(ValidateCamera(cam), "");
        glm::vec3 f = glm::normalize(cam.target - cam.eye);
        glm::vec3 r = glm::normalize(glm::cross(f, cam.up)), u = glm::cross(r, f);
        float maxX = 0.0f, maxY = 0.0f;
        for (int i = 0; i < 8; ++i) {
            glm::vec3 p((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y,
                        (i & 4) ? box.hi.z : box.lo.z);
            glm::vec3 q = p - cam.eye;
            float depth = glm::dot(q, f);
            ASSERT_GT(depth, 0.0f);
            float x, y;
            if (cam.projection == Projection::Perspective) {
                float t = std::tan(0.5f * cam.fovY * 3.14159265f / 180.0f);
                x = glm::dot(q, r) / depth / (t * 1.5f);
                y = glm::dot(q, u) / depth / t;
            } else {
                x = glm::dot(p - cam.target, r) / (0.5f * cam.orthoHeight * 1.5f);
                y = glm::dot(p - cam.target, u) / (0.5f * cam.orthoHeight);
            }
            maxX = std::max(maxX, std::abs(x));
            maxY = std::max(maxY, std::abs(y));
        }
        EXPECT_LE(std::max(maxX, maxY), 1.0f / 1.08f + 1e-3f) << ToString(v);
        EXPECT_GE(std::max(maxX, maxY), 1.0f / 1.08f - 0.03f) << ToString(v);
    }
    EXPECT_EQ(ParseView("side"), View::Side);
    EXPECT_FALSE(ParseView("oblique").has_value());
}

TEST(Lighting, PreethamSkyIsBluerAtTheZenithThanAtTheHorizon) {
    Lighting soft;
    soft.sunAngularRadiusDeg = 0.265f;
    Environment env{soft};
    glm::vec3 zenith = env.Sky({0.0f, 1.0f, 0.0f}), horizon = env.Sky({0.0f, 0.0f, -1.0f});
    EXPECT_GT(zenith.b / zenith.r, horizon.b / horizon.r);
    EXPECT_GT(zenith.b, 0.0f);
    glm::vec3 towardSun =
        env.Sky(glm::normalize(Lighting{}.SunDirection() + glm::vec3(0, 0.05f, 0)));
    EXPECT_GT(towardSun.g, zenith.g);  // circumsolar brightening
    for (int i = 0; i < 100; ++i) {
        glm::vec3 d =
            env.SampleSun({static_cast<float>(i) / 100.0f, static_cast<float>(i % 7) / 7.0f});
        EXPECT_GE(glm::dot(glm::normalize(d), env.SunDirection()),
                  std::cos(0.2651f * 3.14159265f / 180.0f));
        EXPECT_NEAR(glm::length(d), 1.0f, 2e-5f);
    }
}

TEST(Color, TransfersAndViridis) {
    for (float v : {0.0f, 0.01f, 0.2f, 0.5f, 0.9f, 1.0f})
        EXPECT_NEAR(LinearToSrgb(SrgbToLinear(v)), v, 1e-5f);
    EXPECT_EQ(QuantizeUnit(1.0f), 255);
    EXPECT_EQ(QuantizeUnit(-1.0f), 0);
    glm::vec3 lo = Viridis(0.0f), hi = Viridis(1.0f), mid = Viridis(0.5f);
    EXPECT_NEAR(lo.r, 0.267004f, 1e-6f);
    EXPECT_NEAR(hi.g, 0.906157f, 1e-6f);
    EXPECT_NEAR(mid.g, 0.565f, 0.01f);  // entry 128 of the table: (0.128, 0.567, 0.551)
    float last = -1.0f;
    for (int i = 0; i <= 100; ++i) {  // luminance rises monotonically
        glm::vec3 c = SrgbToLinear(Viridis(static_cast<float>(i) / 100.0f));
        float y = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
        EXPECT_GT(y, last);
        last = y;
    }
}

}  // namespace
}  // namespace coniectura::render

namespace coniectura::render {
namespace {

TEST(Sampling, PolynomialCosSinMatchesLibm) {
    for (int i = 0; i <= 4096; ++i) {
        float t = static_cast<float>(i) / 4096.0f;
        glm::vec2 cs = CosSin2Pi(t);
        double a = 2.0 * 3.14159265358979 * t;
        ASSERT_NEAR(cs.x, std::cos(a), 1e-6) << t;
        ASSERT_NEAR(cs.y, std::sin(a), 1e-6) << t;
    }
}

}  // namespace
}  // namespace coniectura::render

namespace coniectura::render {
namespace {

TEST(PathTracer, StudyGroundIsSharedByEveryHypothesis) {
    geom::Model tall = testmodels::SmallBuilding(), low;
    testmodels::AddBox(low, "Lot/Shed", "Wall", {0, 1, 0}, {1, 2, 1});
    Bounds3 study = ModelBounds(tall);
    study.Extend(ModelBounds(low));
    SceneOptions so;
    FitGroundTo(so, study);
    Scene a(testmodels::TestDevice(), tall, so), b(testmodels::TestDevice(), low, so);
    EXPECT_EQ(a.GroundHeight(), b.GroundHeight());
    EXPECT_LT(a.GroundHeight(), 0.0f);
    EXPECT_GT(a.GroundHeight(), -0.01f);
    Scene alone(testmodels::TestDevice(), low);
    EXPECT_GT(alone.GroundHeight(), 0.9f);  // on its own the shed would float nowhere
}

TEST(PathTracer, MovedScenesStillRender) {
    geom::Model m = testmodels::SmallBuilding();
    std::vector<Scene> scenes;
    for (int i = 0; i < 3; ++i) scenes.emplace_back(testmodels::TestDevice(), m);  // reallocates
    Environment env{Lighting{}};
    RenderOptions opt;
    opt.width = opt.height = 32;
    opt.samplesPerPixel = 1;
    Camera cam = FrameView(ModelBounds(m), View::Front, 1.0f);
    Framebuffer a = Render(scenes[0], cam, env, opt), b = Render(scenes[2], cam, env, opt);
    EXPECT_EQ(a.color, b.color);
    EXPECT_GT(*std::max_element(a.elementId.begin(), a.elementId.end()), 0u);
}

}  // namespace
}  // namespace coniectura::render

namespace coniectura::render {
namespace {

TEST(Sampling, PixelKeyGivesTheSameStream) {
    for (uint32_t p : {0u, 7u, 65535u}) {
        for (uint32_t s : {0u, 3u, 15u}) {
            PixelSampler a(42, p, s),
                b = PixelSampler::FromPixelKey(PixelSampler::PixelKey(42, p), s);
            for (uint32_t d = 0; d < 20; ++d) ASSERT_EQ(a.Get(d), b.Get(d));
        }
    }
}

}  // namespace
}  // namespace coniectura::render

namespace coniectura::render {
namespace {

// The 2D samples are uniform: a coarse chi-squared check on a 16 × 16 grid over
// 65,536 draws (fixed seed; the 99.9 % critical value of χ²(255) is ~330).
TEST(Sampling, Get2IsUniformOverTheSquare) {
    std::vector<int> bins(256, 0);
    const int n = 65536;
    for (int i = 0; i < n; ++i) {
        glm::vec2 u = PixelSampler(3, static_cast<uint32_t>(i), 0).Get2(4);
        ASSERT_GE(u.x, 0.0f);
        ASSERT_LT(u.y, 1.0f);
        ++bins[static_cast<int>(u.x * 16) * 16 + static_cast<int>(u.y * 16)];
    }
    double chi2 = 0.0, expected = n / 256.0;
    for (int b : bins) chi2 += (b - expected) * (b - expected) / expected;
    EXPECT_LT(chi2, 330.0);
}

}  // namespace
}  // namespace coniectura::render
