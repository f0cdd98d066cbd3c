#pragma once
// Fixture for tests that use Vulkan: one validated Context per test program (creating one per
// test would dominate run time on lavapipe), and a check after every test that it caused no
// validation error.
#include <memory>

#include <gtest/gtest.h>

#include "engine/context.h"

namespace likeness::test {

engine::Context& shared_context();

class VulkanTest : public ::testing::Test {
 protected:
  void SetUp() override { errors_before_ = shared_context().validation_errors(); }
  void TearDown() override {
    EXPECT_EQ(shared_context().validation_errors(), errors_before_)
        << "this test caused Vulkan validation errors (printed above)";
  }
  engine::Context& context() { return shared_context(); }

 private:
  uint64_t errors_before_ = 0;
};

// For golden-image tests: each test fails at SetUp on any device but lavapipe, because the
// references record llvmpipe's rasterisation. A fixture that overrides SetUp calls this one and
// returns when HasFatalFailure().
class GoldenTest : public VulkanTest {
 protected:
  void SetUp() override {
    VulkanTest::SetUp();
    ASSERT_TRUE(context().info().is_llvmpipe())
        << "golden images are only valid on lavapipe (llvmpipe); this device is " << context().info().name;
  }
};

}  // namespace likeness::test
