// Golden images of the whole avatar frame (engine/avatar_renderer.h) under lavapipe: compute
// pass with the committed GRID basis and its blink shape -> eyeballs (gaze) -> mouth interior ->
// face -> composite over a background photo, at an output size unrelated to the photo's. The
// avatar is the prototype stand-in of kiosk/app/prototype_avatar.h. Besides each golden, each
// test checks a planted property that a wrong render cannot pass (where the blink may change
// pixels, which way the iris moves, where the mouth interior shows).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/motion/basis_file.h"
#include "engine/motion_model_data.h"
#include "kiosk/app/avatar_scene.h"
#include "kiosk/app/prototype_avatar.h"
#include "tests/support/golden.h"
#include "tests/support/vulkan_test.h"
#include "tests/support/expect_error.h"

namespace likeness {
namespace {

constexpr uint32_t kWidth = 480, kHeight = 360;  // 4:3, the photo is near 1:1: letterboxed
constexpr float kJawOpen = 0.6f;                 // mode 1 (the jaw), about 2.3 standard deviations
constexpr test::Tolerance kTolerance{6, 0.003};  // as the face goldens: MSAA edges, filtering

// A stand-in photograph: a vertical gradient with diagonal stripes, nothing like the face's
// checker, so a misplaced or stretched background shows.
RgbaImage make_background(uint32_t width, uint32_t height) {
  RgbaImage image;
  image.width = width;
  image.height = height;
  image.pixels.resize(size_t(width) * height * 4);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const float t = float(y) / float(height);
      const bool stripe = ((x + y) / 24) % 2 == 0;
      uint8_t* p = &image.pixels[(size_t(y) * width + x) * 4];
      p[0] = static_cast<uint8_t>(40 + 60 * t + (stripe ? 20 : 0));
      p[1] = static_cast<uint8_t>(70 + 50 * t);
      p[2] = static_cast<uint8_t>(120 - 40 * t + (stripe ? 20 : 0));
      p[3] = 255;
    }
  return image;
}

motion::Basis committed_basis() {
  return motion::load_basis(std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
}

struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // pixels, x1 and y1 exclusive
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

class AvatarGolden : public test::GoldenTest {
 protected:
  static void SetUpTestSuite() {
    basis_ = std::make_unique<motion::Basis>(committed_basis());
    assets_ = std::make_unique<app::AvatarAssets>(
        app::make_prototype_avatar(*basis_, make_uv_checker(512, 16), make_background(320, 340)));
  }
  static void TearDownTestSuite() {
    scene_.reset();
    assets_.reset();
    basis_.reset();
  }
  void SetUp() override {
    GoldenTest::SetUp();
    if (HasFatalFailure()) return;
    if (!scene_) {
      app::AvatarView view;
      view.width = kWidth;
      view.height = kHeight;
      view.shading = 0.6f;  // shows the surface's shape, not only its uvs
      scene_ = std::make_unique<app::AvatarScene>(context(), *assets_, view);
    }
  }
  RgbaImage render(std::vector<float> alphas, float blink = 0.0f, float yaw = 0.0f, float pitch = 0.0f) {
    app::AvatarPose pose;
    pose.alphas = alphas;
    pose.blink = blink;
    pose.gaze_yaw_degrees = yaw;
    pose.gaze_pitch_degrees = pitch;
    return scene_->render_frame(pose);
  }
  // Screen rectangle of model-space points, grown by `margin` pixels.
  static Rect project(const std::vector<glm::vec3>& points, int margin) {
    const glm::mat4 m = scene_->renderer().camera().clip_from_model;
    float x0 = 1e9f, y0 = 1e9f, x1 = -1e9f, y1 = -1e9f;
    for (const glm::vec3& p : points) {
      const glm::vec4 c = m * glm::vec4(p, 1.0f);
      const float sx = (c.x * 0.5f + 0.5f) * float(kWidth), sy = (c.y * 0.5f + 0.5f) * float(kHeight);
      x0 = std::min(x0, sx), x1 = std::max(x1, sx), y0 = std::min(y0, sy), y1 = std::max(y1, sy);
    }
    return {int(std::floor(x0)) - margin, int(std::floor(y0)) - margin, int(std::ceil(x1)) + margin,
            int(std::ceil(y1)) + margin};
  }
  // Where the blink shape can change pixels: the triangles touching a vertex it moves, per eye
  // (split by the side of the face), before and after the half blink.
  static std::vector<Rect> blink_rects() {
    const uint32_t v_count = basis_->vertex_count;
    const float* blink = &basis_->fields_xyz[size_t(basis_->mode_count) * v_count * 3];
    std::vector<bool> moved(v_count);
    for (uint32_t v = 0; v < v_count; ++v)
      moved[v] = std::abs(blink[3 * v]) + std::abs(blink[3 * v + 1]) + std::abs(blink[3 * v + 2]) > 1e-7f;
    std::vector<glm::vec3> sides[2];
    for (const auto& t : assets_->mesh.triangles) {
      if (!moved[t[0]] && !moved[t[1]] && !moved[t[2]]) continue;
      for (uint32_t v : t) {
        const glm::vec3 p = assets_->mesh.positions[v];
        const glm::vec3 d(blink[3 * v], blink[3 * v + 1], blink[3 * v + 2]);
        sides[p.x > 0.0f ? 1 : 0].push_back(p);
        sides[p.x > 0.0f ? 1 : 0].push_back(p + 0.5f * d);
      }
    }
    return {project(sides[0], 2), project(sides[1], 2)};
  }
  // The eye opening (lid contour) at rest.
  static Rect opening_rect(size_t eye) {
    std::vector<glm::vec3> lids;
    for (uint32_t v : assets_->mesh.vertex_sets.at(eye == 0 ? "right_eye" : "left_eye"))
      lids.push_back(assets_->mesh.positions[v]);
    return project(lids, 1);
  }
  static Rect eye_rect(size_t eye) {
    const auto& e = assets_->eyes[eye];
    return project({e.centre - glm::vec3(e.radius), e.centre + glm::vec3(e.radius)}, 2);
  }
  // The inner-lip opening after deformation (CPU reference of the compute pass).
  static Rect mouth_rect(const std::vector<float>& alphas) {
    engine::MotionModelData model;
    model.vertex_count = basis_->vertex_count;
    model.mode_count = basis_->mode_count;
    model.blend_shape_count = basis_->blend_shape_count;
    for (const auto& p : assets_->mesh.positions) model.base_xyz.insert(model.base_xyz.end(), {p.x, p.y, p.z});
    model.fields_xyz = basis_->fields_xyz;
    const std::vector<double> deformed = engine::evaluate_motion_reference(model, alphas, {});
    std::vector<glm::vec3> lips;
    for (uint32_t v : assets_->mesh.vertex_sets.at("inner_lips"))
      lips.emplace_back(deformed[3 * v], deformed[3 * v + 1], deformed[3 * v + 2]);
    return project(lips, 2);
  }
  // Pixels whose largest channel difference exceeds `threshold`, inside and outside `rects`.
  static std::pair<size_t, size_t> differing(const RgbaImage& a, const RgbaImage& b, const std::vector<Rect>& rects,
                                             int threshold = 6) {
    size_t inside = 0, outside = 0;
    for (uint32_t y = 0; y < a.height; ++y)
      for (uint32_t x = 0; x < a.width; ++x) {
        const size_t i = (size_t(y) * a.width + x) * 4;
        int d = 0;
        for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])));
        if (d <= threshold) continue;
        const bool in = std::any_of(rects.begin(), rects.end(), [&](const Rect& r) { return r.contains(int(x), int(y)); });
        ++(in ? inside : outside);
      }
    return {inside, outside};
  }
  // Mean x of the iris's (blue) pixels inside a rectangle; -1 when there are none.
  static double iris_centroid_x(const RgbaImage& image, const Rect& r) {
    double sum = 0.0;
    size_t n = 0;
    for (int y = std::max(r.y0, 0); y < std::min(r.y1, int(image.height)); ++y)
      for (int x = std::max(r.x0, 0); x < std::min(r.x1, int(image.width)); ++x) {
        const uint8_t* p = &image.pixels[(size_t(y) * image.width + size_t(x)) * 4];
        if (p[2] > p[0] + 45 && p[2] > p[1] + 20) sum += x, ++n;
      }
    return n ? sum / double(n) : -1.0;
  }
  static size_t count_in(const RgbaImage& image, const Rect& r, bool (*pred)(const uint8_t*)) {
    size_t n = 0;
    for (int y = std::max(r.y0, 0); y < std::min(r.y1, int(image.height)); ++y)
      for (int x = std::max(r.x0, 0); x < std::min(r.x1, int(image.width)); ++x)
        if (pred(&image.pixels[(size_t(y) * image.width + size_t(x)) * 4])) ++n;
    return n;
  }

  static std::unique_ptr<motion::Basis> basis_;
  static std::unique_ptr<app::AvatarAssets> assets_;
  static std::unique_ptr<app::AvatarScene> scene_;
};
std::unique_ptr<motion::Basis> AvatarGolden::basis_;
std::unique_ptr<app::AvatarAssets> AvatarGolden::assets_;
std::unique_ptr<app::AvatarScene> AvatarGolden::scene_;

TEST_F(AvatarGolden, Neutral) {
  const RgbaImage image = render({});
  const auto result = test::compare_to_golden(image, "avatar_neutral", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
  // Letterboxed: the photo is narrower than 4:3, so the left and right columns are the border.
  for (const uint32_t x : {0u, kWidth - 1})
    for (const uint32_t y : {0u, kHeight / 2, kHeight - 1})
      for (int c = 0; c < 3; ++c) EXPECT_EQ(image.pixels[(size_t(y) * kWidth + x) * 4 + c], 0) << x << "," << y;
  EXPECT_TRUE(scene_->has_blink());
}

TEST_F(AvatarGolden, MidBlink) {
  const RgbaImage neutral = render({});
  const RgbaImage image = render({}, 0.5f);
  const auto result = test::compare_to_golden(image, "avatar_mid_blink", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
  // The blink shape moves lid vertices only: pixels change around the eyes and nowhere else.
  const auto [inside, outside] = differing(neutral, image, blink_rects());
  EXPECT_GT(inside, 40u) << "the half blink did not change the eyes";
  EXPECT_EQ(outside, 0u) << "the blink changed pixels away from the eyes";
}

TEST_F(AvatarGolden, GazeLeftAndRight) {
  const RgbaImage neutral = render({});
  const RgbaImage left = render({}, 0.0f, -20.0f);
  const RgbaImage right = render({}, 0.0f, 20.0f);
  const auto l = test::compare_to_golden(left, "avatar_gaze_left", kTolerance);
  EXPECT_TRUE(l.passed) << l.message;
  const auto r = test::compare_to_golden(right, "avatar_gaze_right", kTolerance);
  EXPECT_TRUE(r.passed) << r.message;
  // Negative control: the two gazes are not the same picture.
  EXPECT_FALSE(test::compare_images(left, right, kTolerance).passed);
  // The iris moves the way the gaze turns (yaw > 0: the image's right), in both eyes, and only
  // the eyes change.
  for (size_t eye = 0; eye < 2; ++eye) {
    const Rect rect = opening_rect(eye);
    const double xl = iris_centroid_x(left, rect), xn = iris_centroid_x(neutral, rect),
                 xr = iris_centroid_x(right, rect);
    ASSERT_GE(xn, 0.0) << "no iris visible in eye " << eye;
    // 20 degrees turn the iris centre by radius * sin(20) = 0.34 radius: about 5 pixels here.
    EXPECT_LT(xl, xn - 2.0) << "eye " << eye;
    EXPECT_GT(xr, xn + 2.0) << "eye " << eye;
  }
  EXPECT_EQ(differing(neutral, right, {eye_rect(0), eye_rect(1)}).second, 0u);
}

bool is_tooth(const uint8_t* p) { return p[0] > 150 && p[1] > 140 && p[2] > 120 && std::abs(p[0] - p[1]) < 30; }
bool is_cavity(const uint8_t* p) { return p[0] < 80 && p[1] < 30 && p[2] < 35 && p[0] > p[1]; }

TEST_F(AvatarGolden, MouthOpen) {
  const std::vector<float> open{kJawOpen};
  const RgbaImage image = render(open);
  const auto result = test::compare_to_golden(image, "avatar_mouth_open", kTolerance);
  EXPECT_TRUE(result.passed) << result.message;
  // Negative control against a fresh neutral render (never compare_to_golden under another
  // golden's name: accepting goldens would overwrite that one).
  const RgbaImage neutral = render({});
  EXPECT_FALSE(test::compare_images(neutral, image, kTolerance).passed) << "the jaw did not move";

  // Teeth and cavity show through the parted lips, more of them than with the mouth at rest.
  const Rect mouth = mouth_rect(open);
  const size_t teeth = count_in(image, mouth, is_tooth), cavity = count_in(image, mouth, is_cavity);
  EXPECT_GT(teeth, 30u);
  EXPECT_GT(cavity, 100u);
  EXPECT_GT(cavity, 2 * count_in(neutral, mouth, is_cavity)) << "opening the jaw did not open the mouth";

  // Without the interior the same pose differs only inside the lips' opening.
  app::AvatarAssets bare = *assets_;
  bare.mouth = {};
  app::AvatarView view;
  view.width = kWidth;
  view.height = kHeight;
  view.shading = 0.6f;
  app::AvatarScene no_mouth(context(), bare, view);
  app::AvatarPose pose;
  pose.alphas = open;
  const auto [inside, outside] = differing(image, no_mouth.render_frame(pose), {mouth});
  EXPECT_GT(inside, 200u);
  EXPECT_EQ(outside, 0u) << "the mouth interior showed outside the lips";
}

// A track renders pipelined (two frames in flight, no wait per frame) to exactly the frames
// rendered one by one.
TEST_F(AvatarGolden, TrackFramesMatchSingleFrames) {
  synth::MotionTrack track;
  track.fps = 25.0;
  track.alphas = Eigen::MatrixXd::Zero(4, 2);
  track.alphas(1, 0) = 0.3, track.alphas(2, 0) = kJawOpen, track.alphas(3, 1) = -0.2;
  track.blink = {0.0, 0.5, 1.0, 0.0};
  track.gaze = {{0.0, 0.0}, {10.0, 0.0}, {-15.0, 5.0}, {0.0, -10.0}};
  std::vector<RgbaImage> frames;
  scene_->render_track(track, [&](int i, RgbaImage&& image) {
    EXPECT_EQ(i, int(frames.size()));
    frames.push_back(std::move(image));
  });
  ASSERT_EQ(frames.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const RgbaImage single = render({float(track.alphas(i, 0)), float(track.alphas(i, 1))}, float(track.blink[i]),
                                    float(track.gaze[i].yaw), float(track.gaze[i].pitch));
    EXPECT_TRUE(test::compare_images(single, frames[i], {0, 0.0}).passed) << "frame " << i;
  }
  EXPECT_FALSE(test::compare_images(frames[0], frames[2], kTolerance).passed);
  synth::MotionTrack too_wide = track;
  too_wide.alphas = Eigen::MatrixXd::Zero(4, 12);
  EXPECT_THROW(scene_->render_track(too_wide, [](int, RgbaImage&&) {}), Error);
}

// The output size is the caller's: a Cover fit fills the frame with the photo (no bars), and the
// same pose at twice the size shows the same picture.
TEST_F(AvatarGolden, OutputResolutionIsIndependentOfThePhoto) {
  app::AvatarView view;
  view.width = 2 * kWidth;
  view.height = 2 * kHeight;
  view.shading = 0.6f;
  view.samples = 1;
  app::AvatarScene big(context(), *assets_, view);
  const RgbaImage large = big.render_frame({});
  ASSERT_EQ(large.width, 2 * kWidth);
  RgbaImage halved;
  halved.width = kWidth;
  halved.height = kHeight;
  halved.pixels.resize(size_t(kWidth) * kHeight * 4);
  for (uint32_t y = 0; y < kHeight; ++y)
    for (uint32_t x = 0; x < kWidth; ++x)
      for (int c = 0; c < 4; ++c) {
        int sum = 0;
        for (uint32_t dy = 0; dy < 2; ++dy)
          for (uint32_t dx = 0; dx < 2; ++dx) sum += large.pixels[((size_t(2 * y + dy)) * large.width + 2 * x + dx) * 4 + c];
        halved.pixels[(size_t(y) * kWidth + x) * 4 + c] = static_cast<uint8_t>((sum + 2) / 4);
      }
  // Edges and texture filtering differ at the two scales; the picture must not.
  const auto same = test::compare_images(render({}), halved, {24, 0.03});
  EXPECT_TRUE(same.passed) << same.message;

  view.fit = engine::PhotoFit::Cover;
  view.width = kWidth;
  view.height = kHeight;
  app::AvatarScene cover(context(), *assets_, view);
  const RgbaImage covered = cover.render_frame({});
  for (const uint32_t x : {0u, kWidth - 1})
    for (const uint32_t y : {0u, kHeight - 1}) {
      const uint8_t* p = &covered.pixels[(size_t(y) * kWidth + x) * 4];
      EXPECT_GT(p[1], 60) << "corner " << x << "," << y << " is not the photo";
    }
}

// Resizing renews the targets, the cached background and the composite's descriptors while
// frames are in flight: the next frames equal a scene made at the new size, resizing back gives
// the original picture again, and a bad size leaves the scene usable.
TEST_F(AvatarGolden, ResizeMatchesAFreshScene) {
  app::AvatarView view;
  view.width = kWidth;
  view.height = kHeight;
  view.shading = 0.6f;
  app::AvatarScene scene(context(), *assets_, view);
  (void)scene.render_frame({});
  scene.submit_frame({});  // still in flight while resizing
  scene.resize(320, 400);
  const RgbaImage resized = scene.render_frame({});
  view.width = 320;
  view.height = 400;
  app::AvatarScene fresh(context(), *assets_, view);
  EXPECT_TRUE(test::compare_images(fresh.render_frame({}), resized, {0, 0.0}).passed);
  scene.resize(kWidth, kHeight);
  const RgbaImage original = render({});
  EXPECT_TRUE(test::compare_images(original, scene.render_frame({}), {0, 0.0}).passed);
  EXPECT_THROW(scene.resize(0, 10), Error);
  EXPECT_TRUE(test::compare_images(original, scene.render_frame({}), {0, 0.0}).passed);
}

TEST_F(AvatarGolden, InconsistentPartsAreRejected) {
  app::AvatarView view;
  view.width = 64;
  view.height = 64;
  app::AvatarAssets bad = *assets_;
  bad.mouth.vertices[3].anchor = 100000;
  EXPECT_ERROR_CONTAINS(app::AvatarScene scene(context(), bad, view), "mouth vertex 3")
      << "an out-of-range mouth anchor was accepted";
  bad = *assets_;
  bad.eyes[1].radius = 0.0f;
  EXPECT_THROW(app::AvatarScene(context(), bad, view), Error);
  bad = *assets_;
  bad.background_hi = bad.background_lo;
  EXPECT_THROW(app::AvatarScene(context(), bad, view), Error);
}

}  // namespace
}  // namespace likeness
