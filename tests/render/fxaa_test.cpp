// Post-process anti-aliasing (engine/fxaa_pass.h) on lavapipe, single-sampled as `likeness say
// --samples 1 --aa fxaa`. Planted scene: the prototype avatar with a uniform face texture over a
// uniform background, unlit, so without anti-aliasing every silhouette pixel is exactly one of
// the two colours. With fxaa the silhouette must gain intermediate values; without, none (the
// negative control: nothing else in the frame makes them); and flat regions must come through
// unchanged. Then a golden of the photo avatar the user gets, with fxaa.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "avatar/common/image_io.h"
#include "avatar/motion/basis_file.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/photo_avatar.h"
#include "kiosk/app/prototype_avatar.h"
#include "tests/support/default_photo_avatar.h"
#include "tests/support/golden.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {
namespace fs = std::filesystem;

constexpr uint32_t kWidth = 320, kHeight = 240;
constexpr uint8_t kFace = 220, kBackground = 30;  // grey levels of the planted scene
constexpr test::Tolerance kTolerance{6, 0.003};   // as the other avatar goldens

RgbaImage solid(uint32_t width, uint32_t height, uint8_t grey) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.assign(size_t(width) * height * 4, grey);
  for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
  return image;
}

const uint8_t* at(const RgbaImage& image, int x, int y) { return &image.pixels[(size_t(y) * image.width + size_t(x)) * 4]; }
bool is_grey(const uint8_t* p, uint8_t level) { return p[0] == level && p[1] == level && p[2] == level; }

class FxaaRender : public test::GoldenTest {
 protected:
  static void SetUpTestSuite() {
    basis_ = std::make_unique<motion::Basis>(
        motion::load_basis(fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt"));
    assets_ = std::make_unique<app::AvatarAssets>(
        app::make_prototype_avatar(*basis_, solid(64, 64, kFace), solid(64, 64, kBackground)));
  }
  static void TearDownTestSuite() {
    assets_.reset();
    basis_.reset();
  }
  RgbaImage render(engine::PostAntiAliasing aa) {
    app::AvatarView view;
    view.width = kWidth;
    view.height = kHeight;
    view.samples = 1;
    view.aa = aa;
    view.border = glm::vec4(float(kBackground) / 255.0f, float(kBackground) / 255.0f, float(kBackground) / 255.0f, 1.0f);
    app::AvatarScene scene(context(), *assets_, view);
    EXPECT_EQ(scene.renderer().post_aa(), aa);
    return scene.render_frame({});
  }
  // Pixels on the silhouette: background in the hard render with a face-coloured 4-neighbour, or
  // the reverse. Only those whose whole 3x3 neighbourhood is face or background are counted, so
  // the eyes and the mouth interior (their own colours) stay out.
  static std::vector<std::pair<int, int>> silhouette(const RgbaImage& hard) {
    std::vector<std::pair<int, int>> out;
    for (int y = 1; y + 1 < int(hard.height); ++y)
      for (int x = 1; x + 1 < int(hard.width); ++x) {
        int face = 0, back = 0;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            face += is_grey(at(hard, x + dx, y + dy), kFace);
            back += is_grey(at(hard, x + dx, y + dy), kBackground);
          }
        if (face + back == 9 && face > 0 && back > 0) out.emplace_back(x, y);
      }
    return out;
  }
  static bool intermediate(const uint8_t* p) {
    return p[1] > kBackground + 8 && p[1] < kFace - 8;  // clearly between the two levels
  }

  static std::unique_ptr<motion::Basis> basis_;
  static std::unique_ptr<app::AvatarAssets> assets_;
};
std::unique_ptr<motion::Basis> FxaaRender::basis_;
std::unique_ptr<app::AvatarAssets> FxaaRender::assets_;

TEST_F(FxaaRender, SilhouetteGetsIntermediateValuesOnlyWithFxaa) {
  const RgbaImage hard = render(engine::PostAntiAliasing::None);
  const RgbaImage smooth = render(engine::PostAntiAliasing::Fxaa);
  const auto edge = silhouette(hard);
  ASSERT_GT(edge.size(), 200u) << "the planted scene has no silhouette to smooth";
  size_t hard_mid = 0, smooth_mid = 0;
  for (const auto& [x, y] : edge) {
    hard_mid += intermediate(at(hard, x, y));
    smooth_mid += intermediate(at(smooth, x, y));
  }
  std::printf("silhouette: %zu pixels; intermediate without aa %zu, with fxaa %zu\n", edge.size(), hard_mid,
              smooth_mid);
  // Negative control: single-sampled, unlit, uniform colours: a hard edge, nothing in between.
  EXPECT_EQ(hard_mid, 0u);
  // A staircase edge: FXAA blends the pixels beside each step, not the long runs' middles, so a
  // good share but not all of the band changes.
  EXPECT_GT(double(smooth_mid), 0.2 * double(edge.size()));
}

TEST_F(FxaaRender, FlatRegionsAreUnchanged) {
  const RgbaImage hard = render(engine::PostAntiAliasing::None);
  const RgbaImage smooth = render(engine::PostAntiAliasing::Fxaa);
  // Flat: the 5x5 neighbourhood is one colour in the hard render.
  size_t flat = 0, changed = 0;
  for (int y = 2; y + 2 < int(hard.height); ++y)
    for (int x = 2; x + 2 < int(hard.width); ++x) {
      const uint8_t* c = at(hard, x, y);
      bool uniform = true;
      for (int dy = -2; dy <= 2 && uniform; ++dy)
        for (int dx = -2; dx <= 2 && uniform; ++dx)
          uniform = std::equal(c, c + 3, at(hard, x + dx, y + dy));
      if (!uniform) continue;
      ++flat;
      const uint8_t* s = at(smooth, x, y);
      for (int k = 0; k < 3; ++k) changed += std::abs(int(s[k]) - int(c[k])) > 1;
    }
  ASSERT_GT(flat, size_t(kWidth) * kHeight / 2);
  EXPECT_EQ(changed, 0u) << "of " << flat << " flat pixels";
}

// The photo avatar as `likeness say --samples 1 --aa fxaa` draws it, small and square.
TEST_F(FxaaRender, PhotoAvatarGolden) {
  const photo::Avatar avatar = test::build_default_photo_avatar();
  const app::AvatarAssets assets = app::assets_from_avatar(avatar);
  const auto render_photo = [&](engine::PostAntiAliasing aa) {
    app::AvatarView view;
    view.width = view.height = 320;
    view.samples = 1;
    view.aa = aa;
    app::AvatarScene scene(context(), assets, view);
    return scene.render_frame({});
  };
  const RgbaImage image = render_photo(engine::PostAntiAliasing::Fxaa);
  const auto result = test::compare_to_golden(image, "photo_avatar_fxaa", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
  // The same frame without fxaa differs from it only at edges: report by how much.
  const auto hard = test::compare_images(image, render_photo(engine::PostAntiAliasing::None), {1, 0.0});
  std::printf("fxaa vs none on the photo avatar: %s\n", hard.message.c_str());
  EXPECT_FALSE(hard.passed) << "fxaa changed nothing on the photo avatar";

  // fxaa-features: the same pass over the eyes' and mouth's rectangle only. Every pixel it
  // changes, the full pass changes the same way (the copy's margin covers every read), and it
  // changes some but far fewer pixels than the full pass (the photo's texture around is left).
  const RgbaImage features = render_photo(engine::PostAntiAliasing::FxaaFeatures);
  const RgbaImage none = render_photo(engine::PostAntiAliasing::None);
  size_t by_features = 0, by_full = 0, disagree = 0;
  for (size_t i = 0; i < none.pixels.size(); i += 4) {
    bool f = false, a = false, d = false;
    for (size_t k = 0; k < 3; ++k) {
      f |= std::abs(int(features.pixels[i + k]) - int(none.pixels[i + k])) > 1;
      a |= std::abs(int(image.pixels[i + k]) - int(none.pixels[i + k])) > 1;
      d |= std::abs(int(features.pixels[i + k]) - int(image.pixels[i + k])) > 1;
    }
    by_features += f, by_full += a, disagree += f && d;
  }
  std::printf("pixels changed: fxaa %zu, fxaa-features %zu (of which unlike fxaa: %zu)\n", by_full, by_features,
              disagree);
  EXPECT_GT(by_features, 100u);
  EXPECT_LT(double(by_features), 0.5 * double(by_full));
  EXPECT_EQ(disagree, 0u);
}

}  // namespace
}  // namespace likeness
