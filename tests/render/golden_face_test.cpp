// Golden images of the prototype face through the whole engine path (compute pass -> face pass
// -> MSAA resolve -> offscreen readback), pinned to lavapipe.
#include <cmath>

#include <gtest/gtest.h>

#include "avatar/mesh/mesh.h"
#include "kiosk/app/scene.h"
#include "tests/support/golden.h"
#include "tests/support/planted_basis.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

class GoldenFace : public test::GoldenTest {
 protected:
  RgbaImage render(const std::optional<motion::Basis>& basis, std::vector<float> alphas, uint32_t width = 512,
                   uint32_t height = 512) {
    const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
    const app::FaceScene scene = app::make_face_scene(face, basis);
    app::StillRequest request;
    request.width = width;
    request.height = height;
    request.mode_weights = std::move(alphas);
    request.shading = 1.0f;  // shaded, so that the surface shape (not only the UVs) is checked
    return app::render_still(context(), scene, make_uv_checker(512, 16), request);
  }
};

// MSAA edges and texture filtering may differ by a level or two across Mesa point releases.
constexpr test::Tolerance kTolerance{6, 0.003};

TEST_F(GoldenFace, NeutralPrototype) {
  const RgbaImage image = render(std::nullopt, {});
  const auto result = test::compare_to_golden(image, "prototype_neutral", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
}

TEST_F(GoldenFace, DeformedByPlantedAlphas) {
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  const RgbaImage image = render(test::planted_jaw_and_widen_basis(face), {1.0f, 1.0f});
  const auto result = test::compare_to_golden(image, "prototype_planted_alphas", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
}

// A wide frame: MSAA runs only in the face's screen rectangle, the sides get the single-sample
// clear. The golden checks both, and the corners must be exactly the clear colour.
TEST_F(GoldenFace, WideFrameWithPlantedAlphas) {
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  const RgbaImage image = render(test::planted_jaw_and_widen_basis(face), {1.0f, 1.0f}, 768, 432);
  const auto result = test::compare_to_golden(image, "prototype_wide_planted_alphas", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
  const engine::RenderSettings defaults;
  for (const size_t pixel : {size_t(0), size_t(767), size_t(431) * 768, size_t(432) * 768 - 1})
    for (int c = 0; c < 3; ++c)
      EXPECT_EQ(image.pixels[4 * pixel + c], static_cast<uint8_t>(std::lround(defaults.clear_color[c] * 255.0f)))
          << "pixel " << pixel << " channel " << c;
}

// Negative control: the deformed render must not pass as the neutral golden, and zero alphas
// on the planted basis must reproduce the neutral one.
TEST_F(GoldenFace, DeformationIsVisibleAndZeroAlphasAreNeutral) {
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  const auto basis = test::planted_jaw_and_widen_basis(face);
  const auto neutral = test::compare_to_golden(render(basis, {0.0f, 0.0f}), "prototype_neutral", kTolerance);
  EXPECT_TRUE(neutral.passed) << neutral.message;
  const auto deformed = test::compare_to_golden(render(basis, {1.0f, 1.0f}), "prototype_neutral", kTolerance);
  EXPECT_FALSE(deformed.passed) << "the planted deformation did not change the image";
  EXPECT_GT(deformed.fraction_over, 0.01);
}

TEST(GoldenCompare, ToleranceIsEnforced) {
  RgbaImage a = make_uv_checker(64, 4), b = a;
  for (size_t i = 0; i < 40; ++i) b.pixels[4 * i] = static_cast<uint8_t>(b.pixels[4 * i] ^ 0x80);
  EXPECT_TRUE(test::compare_images(a, a, {0, 0.0}).passed);
  EXPECT_FALSE(test::compare_images(a, b, {8, 0.005}).passed);  // 40 / 4096 = 0.98% > 0.5%
  EXPECT_TRUE(test::compare_images(a, b, {8, 0.01}).passed);
  EXPECT_FALSE(test::compare_images(a, make_uv_checker(32, 4), {255, 1.0}).passed) << "size mismatch";
}

}  // namespace
}  // namespace likeness
