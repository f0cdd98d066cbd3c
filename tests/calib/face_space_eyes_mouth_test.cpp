// The eyeballs and the mouth interior in face space (`likeness project`): drawn behind the face
// through the map from model x, y to the rest surface's uv, they show through the eye and mouth
// openings. Seen through an identity warp map (projector pixel (x, y) samples face space at its
// own texel centre), so the frame read back is face space itself. The face texture is one flat
// skin colour and unlit, so the iris (blue) and the cavity (dark red) are told apart from it by
// colour alone. Negative controls: the same avatar with no eyeballs has no iris pixels, and with
// no mouth interior the open mouth stays black.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "kiosk/app/face_space_projection.h"
#include "kiosk/app/prototype_avatar.h"
#include "tests/support/planted_basis.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

constexpr uint32_t kEyeSize = 256;    // face space and the identity map for the eyes
constexpr uint32_t kMouthSize = 1024;  // the parted lips are a few pixels high: finer for the mouth
constexpr uint8_t kSkin[3] = {220, 140, 120};

RgbaImage skin_texture() {
  RgbaImage t;
  t.width = t.height = 64;
  t.pixels.resize(size_t(64) * 64 * 4);
  for (size_t i = 0; i < t.pixels.size(); i += 4)
    t.pixels[i] = kSkin[0], t.pixels[i + 1] = kSkin[1], t.pixels[i + 2] = kSkin[2], t.pixels[i + 3] = 255;
  return t;
}

std::vector<float> identity_map(uint32_t size) {
  std::vector<float> uvm(size_t(size) * size * 3);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      float* p = &uvm[(size_t(y) * size + x) * 3];
      p[0] = (float(x) + 0.5f) / float(size), p[1] = (float(y) + 0.5f) / float(size), p[2] = 1.0f;
    }
  return uvm;
}

const uint8_t* at(const RgbaImage& img, size_t i) { return &img.pixels[4 * i]; }
// The prototype's iris is (0.30, 0.45, 0.62), darker toward its rim; nothing else drawn is blue.
bool iris(const uint8_t* p) { return p[2] > 50 && p[2] > p[0] + 30; }
// The cavity runs from (0.10, 0.02, 0.03) to (0.28, 0.07, 0.08): dark red, not black, not skin.
bool cavity(const uint8_t* p) { return p[0] >= 15 && p[0] <= 90 && p[1] <= 30 && p[2] <= 30 && p[0] > 2 * p[1]; }
bool skin(const uint8_t* p) {
  return std::abs(p[0] - kSkin[0]) <= 2 && std::abs(p[1] - kSkin[1]) <= 2 && std::abs(p[2] - kSkin[2]) <= 2;
}

class FaceSpaceEyesMouthTest : public test::VulkanTest {
 protected:
  mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());

  app::AvatarAssets avatar() const {
    return app::make_prototype_avatar(test::planted_jaw_and_widen_basis(face), skin_texture(), {});
  }
  RgbaImage render(const app::AvatarAssets& assets, float jaw, float yaw, uint32_t size) {
    const std::vector<float> map = identity_map(size);
    app::ProjectionView view;
    view.face_space_size = size;
    app::FaceSpaceProjection projection(context(), assets, {size, size, map}, view);
    const std::vector<float> alphas = {jaw, 0.0f};
    app::AvatarPose pose;
    pose.alphas = alphas;
    pose.gaze_yaw_degrees = yaw;
    return projection.render_frame(pose);
  }
  // Mean u (pixels) of the iris pixels in each half of face space: the two eyes.
  struct Irises {
    int count[2] = {0, 0};
    double u[2] = {0, 0};
  };
  static Irises irises(const RgbaImage& img) {
    Irises r;
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x)
        if (iris(at(img, size_t(y) * img.width + x))) {
          const int side = x < img.width / 2 ? 0 : 1;
          ++r.count[side];
          r.u[side] += x;
        }
    for (int s = 0; s < 2; ++s)
      if (r.count[s] > 0) r.u[s] /= r.count[s];
    return r;
  }
  // The sign of du/dx over the prototype's rest surface (its uvs against model x), from the mesh
  // itself: the direction in face space that a gaze toward +x must move the iris.
  double du_dx_sign() const {
    double mx = 0, mu = 0;
    for (size_t i = 0; i < face.vertex_count(); ++i) mx += face.positions[i].x, mu += face.uvs[i].x;
    mx /= double(face.vertex_count()), mu /= double(face.vertex_count());
    double c = 0;
    for (size_t i = 0; i < face.vertex_count(); ++i) c += (face.positions[i].x - mx) * (face.uvs[i].x - mu);
    return c > 0 ? 1.0 : -1.0;
  }
};

TEST_F(FaceSpaceEyesMouthTest, TheIrisesMoveWithTheGazeAndShowOnlyThroughTheEyeOpenings) {
  const app::AvatarAssets assets = avatar();
  const RgbaImage toward_plus_x = render(assets, 0.0f, 25.0f, kEyeSize),
                   toward_minus_x = render(assets, 0.0f, -25.0f, kEyeSize);
  const Irises a = irises(toward_plus_x), b = irises(toward_minus_x);
  const double sign = du_dx_sign();
  for (int s = 0; s < 2; ++s) {
    std::printf("eye %d: yaw +25: %d iris px at u %.2f; yaw -25: %d iris px at u %.2f (du/dx sign %+.0f)\n", s,
                a.count[s], a.u[s], b.count[s], b.u[s], sign);
    ASSERT_GT(a.count[s], 20) << "eye " << s;
    ASSERT_GT(b.count[s], 20) << "eye " << s;
    // 50 degrees of turn moves the iris by a good part of its own width (about 10 px here).
    EXPECT_GT(sign * (a.u[s] - b.u[s]), 2.0) << "eye " << s;
  }

  // Behind the face: without eyeballs the face is drawn the same wherever it covers face space;
  // the eyeballs change only pixels the face leaves open (black without them).
  app::AvatarAssets no_eyes = assets;
  no_eyes.eyes.clear();
  const RgbaImage bare = render(no_eyes, 0.0f, 25.0f, kEyeSize);
  const Irises none = irises(bare);
  EXPECT_EQ(none.count[0] + none.count[1], 0);  // negative control: no eyeballs, no iris
  int face_changed = 0, opening_filled = 0;
  for (size_t i = 0; i < size_t(kEyeSize) * kEyeSize; ++i) {
    const uint8_t *with = at(toward_plus_x, i), *without = at(bare, i);
    const bool same = with[0] == without[0] && with[1] == without[1] && with[2] == without[2];
    if (skin(without) && !same) ++face_changed;
    if (!skin(without) && !same) ++opening_filled;
  }
  std::printf("eyeballs drawn: %d pixels of the openings filled, %d face pixels changed\n", opening_filled,
              face_changed);
  EXPECT_GT(opening_filled, 100);
  EXPECT_EQ(face_changed, 0);
}

TEST_F(FaceSpaceEyesMouthTest, AnOpenJawShowsTheCavityBetweenTheLipsWhereTheRestFaceWasSkin) {
  const float kJaw = 0.6f;
  const app::AvatarAssets assets = avatar();
  const RgbaImage rest = render(assets, 0.0f, 0.0f, kMouthSize), open = render(assets, kJaw, 0.0f, kMouthSize);
  int cavity_over_skin = 0, cavity_at_rest = 0, cavity_open = 0;
  for (size_t i = 0; i < size_t(kMouthSize) * kMouthSize; ++i) {
    cavity_at_rest += cavity(at(rest, i));
    cavity_open += cavity(at(open, i));
    cavity_over_skin += cavity(at(open, i)) && skin(at(rest, i));
  }
  std::printf("cavity pixels: rest %d, jaw 0.6 %d, of them skin at rest %d\n", cavity_at_rest, cavity_open,
              cavity_over_skin);
  EXPECT_GT(cavity_over_skin, 50);
  EXPECT_GT(cavity_open, cavity_at_rest + 50);

  // Negative control: no mouth interior, the opened mouth is black (the clear colour), no cavity.
  app::AvatarAssets no_mouth = assets;
  no_mouth.mouth = {};
  const RgbaImage hollow = render(no_mouth, kJaw, 0.0f, kMouthSize);
  int hollow_cavity = 0, hollow_black_over_skin = 0;
  for (size_t i = 0; i < size_t(kMouthSize) * kMouthSize; ++i) {
    hollow_cavity += cavity(at(hollow, i));
    const uint8_t* p = at(hollow, i);
    hollow_black_over_skin += p[0] == 0 && p[1] == 0 && p[2] == 0 && skin(at(rest, i));
  }
  std::printf("no mouth interior, jaw 0.6: %d cavity pixels, %d black where the rest face was skin\n", hollow_cavity,
              hollow_black_over_skin);
  EXPECT_EQ(hollow_cavity, 0);
  EXPECT_GT(hollow_black_over_skin, 50);
  // Behind the face: wherever the face covers face space, the interior changes nothing.
  int face_changed = 0;
  for (size_t i = 0; i < size_t(kMouthSize) * kMouthSize; ++i) {
    const uint8_t *with = at(open, i), *without = at(hollow, i);
    face_changed += skin(without) && (with[0] != without[0] || with[1] != without[1] || with[2] != without[2]);
  }
  EXPECT_EQ(face_changed, 0);
}

}  // namespace
}  // namespace likeness
