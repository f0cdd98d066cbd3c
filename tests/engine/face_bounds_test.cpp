// The MSAA render area must contain every deformed vertex (else the face would be cut off);
// checked against the CPU reference of equation 1 for random weights.
#include <gtest/gtest.h>

#include <glm/vec4.hpp>

#include "engine/camera.h"
#include "engine/face_bounds.h"
#include "tests/support/planted_model.h"

namespace likeness {
namespace {

// Counts the deformed vertices whose pixel position falls outside `rect`.
int vertices_outside(const engine::MotionModelData& model, const std::vector<float>& modes,
                     const std::vector<float>& blends, const glm::mat4& clip, VkExtent2D extent, VkRect2D rect) {
  const auto deformed = engine::evaluate_motion_reference(model, modes, blends);
  int outside = 0;
  for (uint32_t v = 0; v < model.vertex_count; ++v) {
    const glm::vec4 c = clip * glm::vec4(float(deformed[3 * v]), float(deformed[3 * v + 1]), float(deformed[3 * v + 2]), 1.0f);
    const float x = (c.x / c.w * 0.5f + 0.5f) * float(extent.width);
    const float y = (c.y / c.w * 0.5f + 0.5f) * float(extent.height);
    const bool on_screen = x >= 0.0f && y >= 0.0f && x <= float(extent.width) && y <= float(extent.height);
    if (!on_screen) continue;  // clipped anyway; the rectangle is clamped to the frame
    if (x < float(rect.offset.x) || y < float(rect.offset.y) || x > float(rect.offset.x) + float(rect.extent.width) ||
        y > float(rect.offset.y) + float(rect.extent.height))
      ++outside;
  }
  return outside;
}

TEST(FaceBounds, RectContainsEveryDeformedVertex) {
  auto model = test::random_motion_model(2000, 9, 1);
  for (auto& v : model.base_xyz) v *= 0.3f;  // face in the middle of a wider frame
  for (auto& v : model.fields_xyz) v *= 0.1f;  // displacements of the order a face has
  const engine::FaceBounds bounds(model);
  const VkExtent2D extent{1920, 1080};
  const glm::mat4 clip = engine::fit_front_orthographic(glm::vec3(-10.0f), glm::vec3(10.0f), 1920.0f / 1080.0f);
  for (uint32_t trial = 0; trial < 20; ++trial) {
    const auto modes = test::random_weights(9, 100 + trial);
    const auto blends = test::random_weights(1, 200 + trial);
    const VkRect2D rect = bounds.screen_rect(clip, extent, modes, blends, 0);
    EXPECT_EQ(vertices_outside(model, modes, blends, clip, extent, rect), 0) << "trial " << trial;
    EXPECT_LT(uint64_t(rect.extent.width) * rect.extent.height, uint64_t(extent.width) * extent.height)
        << "the rectangle should not be the whole frame here";
  }
}

// Negative control: the rectangle of the undeformed face does not hold the deformed one, so the
// growth term above is what makes the bound safe.
TEST(FaceBounds, UndeformedRectMissesDeformedVertices) {
  auto model = test::random_motion_model(2000, 9, 1);
  for (auto& v : model.base_xyz) v *= 0.3f;
  for (auto& v : model.fields_xyz) v *= 0.1f;
  const engine::FaceBounds bounds(model);
  const VkExtent2D extent{1920, 1080};
  const glm::mat4 clip = engine::fit_front_orthographic(glm::vec3(-10.0f), glm::vec3(10.0f), 1920.0f / 1080.0f);
  const auto modes = test::random_weights(9, 100);
  const auto blends = test::random_weights(1, 200);
  const VkRect2D rest = bounds.screen_rect(clip, extent, {}, {}, 0);
  EXPECT_GT(vertices_outside(model, modes, blends, clip, extent, rest), 0);
}

TEST(FaceBounds, OffScreenFaceGivesAnEmptyRect) {
  const auto model = test::random_motion_model(100, 0, 0);
  const engine::FaceBounds bounds(model);
  glm::mat4 clip = engine::fit_front_orthographic(glm::vec3(-10.0f), glm::vec3(10.0f), 1.0f);
  clip[3][0] += 10.0f;  // shift everything far to the right
  const VkRect2D rect = bounds.screen_rect(clip, {512, 512}, {}, {});
  EXPECT_EQ(rect.extent.width * rect.extent.height, 0u);
}

}  // namespace
}  // namespace likeness
