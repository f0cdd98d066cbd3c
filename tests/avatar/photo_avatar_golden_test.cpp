// Golden images of the PHOTO avatar under lavapipe: the bundled astronaut.png built through
// `likeness build`'s library path (load_photo -> dlib points -> build_avatar with eyes and mouth ->
// the package's parts as the renderer draws them), rendered neutral and with the jaw open.
// The prototype goldens (tests/render/avatar_golden_test.cpp) prove the passes on a stand-in;
// these prove the avatar a user gets: the fitted mesh over the whole photo, the synthesized
// eyes and the mouth interior placed from the fitted lips. A negative control shows that a
// changed alpha cannot pass the comparison, so the tolerance is tighter than the motion.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "avatar/capture/shape_model.h"
#include "avatar/common/image_io.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/photo_file.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/photo_avatar.h"
#include "tests/support/golden.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {
namespace fs = std::filesystem;

// Small and square (the photo is 512 x 512): about 40 px of mouth, enough to see the teeth.
constexpr uint32_t kSize = 320;
constexpr float kJawOpen = 0.6f;                 // mode 1 (the jaw), as the prototype goldens
constexpr test::Tolerance kTolerance{6, 0.003};  // as the other avatar goldens: MSAA edges, filtering

photo::Avatar build_default_avatar() {
  const photo::Photo photo =
      photo::load_photo(fs::path(LIKENESS_SOURCE_DIR) / "avatar/photo/default/astronaut.png");
  photo::BuildReport report;
  const auto model = capture::ShapeModel::load();
  const photo::FeaturePoints points = photo::detect_feature_points(photo, *model, "astronaut.png", report);
  const mesh::Mesh prototype = mesh::load_mesh(mesh::prototype_mesh_path());
  const motion::Basis basis =
      motion::load_basis(fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  return photo::build_avatar(photo, points, prototype, basis, photo::BuildSettings{}, report);
}

class PhotoAvatarGolden : public test::VulkanTest {
 protected:
  static void SetUpTestSuite() {
    avatar_ = std::make_unique<photo::Avatar>(build_default_avatar());
    assets_ = std::make_unique<app::AvatarAssets>(app::assets_from_avatar(*avatar_));
  }
  static void TearDownTestSuite() {
    scene_.reset();
    assets_.reset();
    avatar_.reset();
  }
  void SetUp() override {
    VulkanTest::SetUp();
    ASSERT_TRUE(context().info().is_llvmpipe())
        << "golden images are only valid on lavapipe (llvmpipe); this device is " << context().info().name;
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

}  // namespace
}  // namespace likeness
