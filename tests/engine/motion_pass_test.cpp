// The compute pass against the CPU reference (Eigen, double precision), with a negative control.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "engine/frames.h"
#include "engine/motion_pass.h"
#include "engine/upload.h"
#include "tests/support/planted_model.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

using test::VulkanTest;

// Runs the pass once and returns the deformed xyz per vertex.
std::vector<float> run_on_gpu(engine::Context& context, const engine::MotionPass& pass,
                              const std::vector<float>& modes, const std::vector<float>& blends) {
  engine::FrameRing frames(context);
  engine::Buffer readback(context, VkDeviceSize(pass.vertex_count()) * 16, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                          engine::MemoryUse::Readback, "deformed_readback");
  engine::FrameContext& frame = frames.begin();
  pass.record(frame.cmd, modes, blends);
  VkBufferCopy region{0, 0, readback.size()};
  vkCmdCopyBuffer(frame.cmd, pass.deformed_positions(), readback, 1, &region);
  engine::buffer_barrier(frame.cmd, readback, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
  frames.submit();
  frames.wait(frame);
  readback.invalidate_for_read();
  std::vector<float> xyzw(size_t(pass.vertex_count()) * 4);
  std::memcpy(xyzw.data(), readback.mapped(), xyzw.size() * sizeof(float));
  std::vector<float> xyz;
  xyz.reserve(size_t(pass.vertex_count()) * 3);
  for (uint32_t v = 0; v < pass.vertex_count(); ++v) {
    EXPECT_EQ(xyzw[4 * v + 3], 1.0f);
    xyz.insert(xyz.end(), {xyzw[4 * v], xyzw[4 * v + 1], xyzw[4 * v + 2]});
  }
  return xyz;
}

// max |gpu - reference| / max |reference|
double relative_error(const std::vector<float>& gpu, const std::vector<double>& reference) {
  double worst = 0.0, scale = 0.0;
  for (size_t i = 0; i < reference.size(); ++i) {
    worst = std::max(worst, std::abs(double(gpu[i]) - reference[i]));
    scale = std::max(scale, std::abs(reference[i]));
  }
  return worst / scale;
}

struct Case {
  uint32_t vertices, modes, blends;
};

class MotionPassTest : public VulkanTest, public ::testing::WithParamInterface<Case> {};

TEST_P(MotionPassTest, MatchesCpuReference) {
  const Case c = GetParam();
  const auto model = test::random_motion_model(c.vertices, c.modes, c.blends);
  const auto modes = test::random_weights(c.modes, 11);
  const auto blends = test::random_weights(c.blends, 12);
  engine::Uploader uploader(context());
  const engine::MotionPass pass(context(), uploader, model);
  const auto gpu = run_on_gpu(context(), pass, modes, blends);
  const auto reference = engine::evaluate_motion_reference(model, modes, blends);
  ASSERT_EQ(gpu.size(), reference.size());
  EXPECT_LE(relative_error(gpu, reference), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Sizes, MotionPassTest,
                         ::testing::Values(Case{468, 9, 1}, Case{10'000, 16, 4}, Case{100'000, 16, 4},
                                           Case{1, 1, 0}, Case{65, 0, 0}),
                         [](const auto& param_info) {
                           return std::to_string(param_info.param.vertices) + "v_" + std::to_string(param_info.param.modes) +
                                  "m_" + std::to_string(param_info.param.blends) + "b";
                         });

// Negative controls: the same comparison must fail when the GPU is given a slightly different
// weight, and when a blend shape is dropped. If these passed, the check above would prove nothing.
TEST_F(VulkanTest, ComparisonDetectsAPerturbedWeight) {
  const auto model = test::random_motion_model(4096, 16, 4);
  const auto modes = test::random_weights(16, 11);
  const auto blends = test::random_weights(4, 12);
  engine::Uploader uploader(context());
  const engine::MotionPass pass(context(), uploader, model);
  const auto reference = engine::evaluate_motion_reference(model, modes, blends);

  auto perturbed = modes;
  perturbed[15] += 1e-3f;  // the last mode: catches an off-by-one in the field loop too
  EXPECT_GT(relative_error(run_on_gpu(context(), pass, perturbed, blends), reference), 1e-5);

  const std::vector<float> no_blends;
  EXPECT_GT(relative_error(run_on_gpu(context(), pass, modes, no_blends), reference), 1e-5);
}

TEST(MotionModelData, RejectsInconsistentModels) {
  auto model = test::random_motion_model(10, 2, 0);
  model.fields_xyz.pop_back();
  EXPECT_THROW(engine::validate_motion_model(model), std::invalid_argument);
  model = test::random_motion_model(10, 17, 0);
  EXPECT_THROW(engine::validate_motion_model(model), std::invalid_argument);
  model = test::random_motion_model(10, 2, 0);
  model.base_xyz[4] = std::nanf("");
  EXPECT_THROW(engine::validate_motion_model(model), std::invalid_argument);
}

}  // namespace
}  // namespace likeness
