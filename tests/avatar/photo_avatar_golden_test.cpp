// Golden images of the PHOTO avatar under lavapipe: the bundled astronaut.png built through
// `likeness build`'s library path (load_photo -> dlib points -> build_avatar with eyes and mouth ->
// the package's parts as the renderer draws them), rendered neutral and with the jaw open.
// The prototype goldens (tests/render/avatar_golden_test.cpp) prove the passes on a stand-in;
// these prove the avatar a user gets: the fitted mesh over the whole photo, the synthesized
// eyes and the mouth interior placed from the fitted lips. A negative control shows that a
// changed alpha cannot pass the comparison, so the tolerance is tighter than the motion.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec2.hpp>
#include <gtest/gtest.h>

#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/photo_avatar.h"
#include "tests/support/default_photo_avatar.h"
#include "tests/support/golden.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {
namespace fs = std::filesystem;

// Small and square (the photo is 512 x 512): about 40 px of mouth, enough to see the teeth.
constexpr uint32_t kSize = 320;
constexpr float kJawOpen = 0.6f;                 // mode 1 (the jaw), as the prototype goldens
constexpr test::Tolerance kTolerance{6, 0.003};  // as the other avatar goldens: MSAA edges, filtering

class PhotoAvatarGolden : public test::GoldenTest {
 protected:
  static void SetUpTestSuite() {
    avatar_ = std::make_unique<photo::Avatar>(test::build_default_photo_avatar());
    assets_ = std::make_unique<app::AvatarAssets>(app::assets_from_avatar(*avatar_));
  }
  static void TearDownTestSuite() {
    scene_.reset();
    assets_.reset();
    avatar_.reset();
  }
  void SetUp() override {
    GoldenTest::SetUp();
    if (HasFatalFailure()) return;
    if (!scene_) {
      app::AvatarView view;  // as `likeness say`: unlit photo, 4x MSAA, the photo contained
      view.width = view.height = kSize;
      scene_ = std::make_unique<app::AvatarScene>(context(), *assets_, view);
    }
  }
  RgbaImage render(std::vector<float> alphas) {
    app::AvatarPose pose;
    pose.alphas = alphas;
    return scene_->render_frame(pose);
  }
  static RgbaImage reference(const std::string& name) {
    return load_image_rgba(fs::path(LIKENESS_SOURCE_DIR) / "tests/golden" / (name + ".png"));
  }
  // A negative control: `image` must fail the comparison with the committed reference `name`.
  static void expect_rejected(const std::string& name, const RgbaImage& image, const std::string& what) {
    const auto result = test::compare_images(reference(name), image, kTolerance);
    EXPECT_FALSE(result.passed) << what << " passed the golden " << name << ": " << result.message;
    std::printf("negative control (%s vs %s): %s\n", what.c_str(), name.c_str(), result.message.c_str());
  }

  static std::unique_ptr<photo::Avatar> avatar_;
  static std::unique_ptr<app::AvatarAssets> assets_;
  static std::unique_ptr<app::AvatarScene> scene_;
};
std::unique_ptr<photo::Avatar> PhotoAvatarGolden::avatar_;
std::unique_ptr<app::AvatarAssets> PhotoAvatarGolden::assets_;
std::unique_ptr<app::AvatarScene> PhotoAvatarGolden::scene_;

TEST_F(PhotoAvatarGolden, Neutral) {
  ASSERT_TRUE(avatar_->eyes.has_value());
  ASSERT_TRUE(avatar_->mouth.has_value());
  const RgbaImage image = render({});
  const auto result = test::compare_to_golden(image, "photo_avatar_neutral", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
  // Negative controls against the reference itself (never compare_to_golden under this name
  // with another picture: accepting goldens would overwrite it). A small change of one alpha
  // (mode 2, 0.25: about one standard deviation) is a visibly different face and must fail.
  const RgbaImage moved = render({0.0f, 0.25f});
  expect_rejected("photo_avatar_neutral", moved, "alpha 2 = 0.25");
}

TEST_F(PhotoAvatarGolden, MouthOpen) {
  const RgbaImage image = render({kJawOpen});
  const auto result = test::compare_to_golden(image, "photo_avatar_mouth_open", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
  // The jaw a quarter less open must fail: the golden pins the jaw's travel, not only "open".
  const RgbaImage less = render({0.75f * kJawOpen});
  expect_rejected("photo_avatar_mouth_open", less, "alpha 1 = 0.45");
  expect_rejected("photo_avatar_neutral", image, "the open mouth");
}

// The mouth close up (the framing narrowed to the mouth; the mesh covers the whole photo, so the
// picture stays right): the teeth are a few pixels at 320x320, here about 15. Besides the
// golden, the planted properties of the teeth: gaps between them, a gum line above the upper
// teeth, and darker teeth toward the back of the arch.
class PhotoAvatarMouth : public PhotoAvatarGolden {
 protected:
  static constexpr uint32_t kWidth = 320, kHeight = 160;
  void SetUp() override {
    PhotoAvatarGolden::SetUp();
    if (!closeup_) closeup_ = make_closeup(*assets_);
  }
  // A scene whose framing is the mouth: the upper arch and a little of the lips' corners.
  std::unique_ptr<app::AvatarScene> make_closeup(app::AvatarAssets assets) {
    const mesh::Mesh& m = avatar_->mouth->mesh;
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (uint32_t v : m.vertex_sets.at("upper_teeth")) lo = glm::min(lo, m.positions[v]), hi = glm::max(hi, m.positions[v]);
    const glm::vec2 centre(0.5f * (lo.x + hi.x), lo.y);
    const float half = 0.8f * (hi.x - lo.x);
    assets.background_lo = centre - glm::vec2(half, 0.5f * half);
    assets.background_hi = centre + glm::vec2(half, 0.5f * half);
    app::AvatarView view;
    view.width = kWidth;
    view.height = kHeight;
    return std::make_unique<app::AvatarScene>(context(), assets, view);
  }
  static void TearDownTestSuite() {
    closeup_.reset();
    PhotoAvatarGolden::TearDownTestSuite();
  }
  RgbaImage render_closeup(std::vector<float> alphas) {
    app::AvatarPose pose;
    pose.alphas = alphas;
    return closeup_->render_frame(pose);
  }
  // Pixel of a model-space point in the close-up.
  static glm::ivec2 pixel(const glm::vec3& p) {
    const glm::vec4 c = closeup_->renderer().camera().clip_from_model * glm::vec4(p, 1.0f);
    return {int(std::floor((c.x * 0.5f + 0.5f) * float(kWidth))), int(std::floor((c.y * 0.5f + 0.5f) * float(kHeight)))};
  }
  // The pixel row through the middle of the upper central incisors' crowns, and the columns of
  // the whole upper arch.
  static void upper_teeth_row(int& row, int& x0, int& x1) {
    const mesh::Mesh& m = avatar_->mouth->mesh;
    const auto& teeth = m.vertex_sets.at("upper_teeth");
    float mid = 0.0f, lo = 1e30f, hi = -1e30f;
    for (uint32_t v : teeth) lo = std::min(lo, m.positions[v].x), hi = std::max(hi, m.positions[v].x);
    mid = 0.5f * (lo + hi);
    float best = 1e30f, y = 0.0f;
    for (uint32_t v : teeth)
      if (std::abs(m.uvs[v].y - 0.5f) < 0.01f && std::abs(m.positions[v].x - mid) < best)
        best = std::abs(m.positions[v].x - mid), y = m.positions[v].y;
    row = pixel({mid, y, 0.0f}).y;
    x0 = pixel({lo, y, 0.0f}).x, x1 = pixel({hi, y, 0.0f}).x;
  }
  static bool is_tooth(const uint8_t* p) {
    return p[0] + p[1] + p[2] > 3 * 110 && std::abs(int(p[0]) - int(p[1])) < 40;
  }
  static bool is_gum(const uint8_t* p) { return p[0] > 60 && p[0] > 1.7 * p[1] && p[0] > 1.7 * p[2]; }
  // Separate runs of tooth pixels along a row (a run shorter than 2 pixels is noise).
  static int tooth_runs(const RgbaImage& image, int row, int x0, int x1) {
    int runs = 0, length = 0;
    for (int x = std::max(x0, 0); x <= std::min(x1, int(image.width) - 1) + 1; ++x) {
      const bool tooth = x <= x1 && x < int(image.width) && is_tooth(&image.pixels[(size_t(row) * image.width + size_t(x)) * 4]);
      if (tooth) ++length;
      else {
        if (length >= 2) ++runs;
        length = 0;
      }
    }
    return runs;
  }
  // Pixels in columns x0..x1 (the arch: the photo's own dark lip corners lie outside it).
  static size_t count(const RgbaImage& image, int x0, int x1, bool (*pred)(const uint8_t*)) {
    size_t n = 0;
    for (uint32_t y = 0; y < image.height; ++y)
      for (int x = x0; x <= x1; ++x) n += pred(&image.pixels[(size_t(y) * image.width + size_t(x)) * 4]) ? 1 : 0;
    return n;
  }
  static double mean_luminance(const RgbaImage& image, int row, int x0, int x1) {
    double sum = 0.0;
    int n = 0;
    for (int x = x0; x < x1; ++x) {
      const uint8_t* p = &image.pixels[(size_t(row) * image.width + size_t(x)) * 4];
      if (is_tooth(p) || p[0] + p[1] + p[2] > 3 * 40) sum += 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2], ++n;
    }
    return n ? sum / n : 0.0;
  }

  static std::unique_ptr<app::AvatarScene> closeup_;
};
std::unique_ptr<app::AvatarScene> PhotoAvatarMouth::closeup_;

TEST_F(PhotoAvatarMouth, TeethCloseUp) {
  const RgbaImage image = render_closeup({kJawOpen});
  const auto result = test::compare_to_golden(image, "photo_avatar_teeth_closeup", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;

  int row = 0, x0 = 0, x1 = 0;
  upper_teeth_row(row, x0, x1);
  ASSERT_TRUE(row > 0 && row < int(kHeight) && x0 > 0 && x1 < int(kWidth) && x1 - x0 > 100) << row << " " << x0 << " " << x1;
  // Tooth gaps: the ten upper teeth read as separate teeth along the row through their crowns
  // (the outermost premolars may be too dark to count as tooth pixels).
  const int runs = tooth_runs(image, row, x0, x1);
  std::printf("upper row %d, x %d..%d: %d separate teeth\n", row, x0, x1, runs);
  EXPECT_GE(runs, 7);  // measured: 8 (lavapipe); 1 for a flat arch
  EXPECT_LE(runs, 10);
  // Darker toward the back: the outer fifths of the arch against its middle fifth.
  const int fifth = (x1 - x0) / 5;
  const double middle = mean_luminance(image, row, x0 + 2 * fifth, x0 + 3 * fifth);
  const double sides = 0.5 * (mean_luminance(image, row, x0, x0 + fifth) + mean_luminance(image, row, x1 - fifth, x1));
  std::printf("luminance: middle %.1f, outer fifths %.1f\n", middle, sides);
  EXPECT_LT(sides, 0.75 * middle);
  // A gum line shows between the lips and the teeth.
  const size_t gums = count(image, x0, x1, is_gum);
  std::printf("gum pixels: %zu\n", gums);
  EXPECT_GT(gums, 150u);

  // Negative controls, the same pose with the interior changed: (1) every tooth and gum vertex
  // in one flat tooth colour (as before the teeth were shaded): no gum line, no darkening toward
  // the back; (2) the cavity alone: no teeth found.
  const std::vector<float> open{kJawOpen};
  app::AvatarPose pose;
  pose.alphas = open;
  const auto is_cavity = [](const engine::MouthVertex& v) { return v.color.r < 0.1f; };
  app::AvatarAssets flat = *assets_;
  for (engine::MouthVertex& v : flat.mouth.vertices)
    if (!is_cavity(v)) v.color = {0.80f, 0.76f, 0.66f, 1.0f};
  const RgbaImage flat_image = make_closeup(flat)->render_frame(pose);
  const double flat_ratio = 0.5 * (mean_luminance(flat_image, row, x0, x0 + fifth) +
                                   mean_luminance(flat_image, row, x1 - fifth, x1)) /
                            mean_luminance(flat_image, row, x0 + 2 * fifth, x0 + 3 * fifth);
  const size_t flat_gums = count(flat_image, x0, x1, is_gum);
  std::printf("flat teeth: outer/middle luminance %.2f, %zu gum pixels\n", flat_ratio, flat_gums);
  EXPECT_GT(flat_ratio, 0.85);
  EXPECT_LT(flat_gums, gums / 10);
  app::AvatarAssets cavity_only = *assets_;
  std::vector<uint32_t> kept;
  const auto& mv = cavity_only.mouth.vertices;
  for (size_t i = 0; i < cavity_only.mouth.indices.size(); i += 3) {
    const uint32_t* t = &cavity_only.mouth.indices[i];
    if (is_cavity(mv[t[0]]) && is_cavity(mv[t[1]]) && is_cavity(mv[t[2]])) kept.insert(kept.end(), t, t + 3);
  }
  cavity_only.mouth.indices = kept;
  const int cavity_runs = tooth_runs(make_closeup(cavity_only)->render_frame(pose), row, x0, x1);
  std::printf("cavity alone: %d teeth\n", cavity_runs);
  EXPECT_EQ(cavity_runs, 0);
}

}  // namespace
}  // namespace likeness
