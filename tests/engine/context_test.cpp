#include <cstdlib>

#include <gtest/gtest.h>

#include "engine/context.h"
#include "engine/vk_check.h"
#include "tests/support/vulkan_test.h"

namespace likeness {
namespace {

using test::VulkanTest;

TEST_F(VulkanTest, RunsOnLavapipeWithValidation) {
  EXPECT_TRUE(context().info().is_llvmpipe()) << "tests are pinned to lavapipe, got " << context().info().name;
  EXPECT_TRUE(context().validation_enabled());
  EXPECT_GE(context().info().api_version, VK_API_VERSION_1_3);
}

// Negative control for the validation counter every other test relies on: a deliberate misuse
// must be counted. The fixture's own check is bypassed by restoring nothing: we assert the delta.
TEST(ValidationCounter, CountsADeliberateError) {
  engine::ContextOptions options;
  options.validation = engine::Validation::Required;
  options.print_validation_messages = false;
  engine::Context context(options);
  const uint64_t before = context.validation_errors();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = 0;  // VUID-VkBufferCreateInfo-size-00912: size must be greater than 0
  info.usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
  VkBuffer buffer = VK_NULL_HANDLE;
  vkCreateBuffer(context.device(), &info, nullptr, &buffer);
  if (buffer) vkDestroyBuffer(context.device(), buffer, nullptr);
  EXPECT_GT(context.validation_errors(), before);
}

TEST(DeviceSelection, UnknownSelectorIsAClearError) {
  engine::ContextOptions options;
  options.validation = engine::Validation::Off;
  options.device_selector = "no-such-gpu-xyz";
  const char* env = std::getenv("LIKENESS_DEVICE");
  if (env && *env) GTEST_SKIP() << "LIKENESS_DEVICE is set and overrides the selector";
  try {
    engine::Context context(options);
    FAIL() << "expected VulkanError";
  } catch (const engine::VulkanError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-gpu-xyz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("llvmpipe"), std::string::npos) << "should list devices: " << e.what();
  }
}

TEST(DeviceSelection, SelectsByNameAndIndex) {
  if (const char* env = std::getenv("LIKENESS_DEVICE"); env && *env) GTEST_SKIP();
  engine::ContextOptions options;
  options.validation = engine::Validation::Off;
  options.device_selector = "LLVMPIPE";  // case-insensitive substring
  engine::Context by_name(options);
  EXPECT_TRUE(by_name.info().is_llvmpipe());
  options.device_selector = "0";
  engine::Context by_index(options);
  EXPECT_EQ(by_index.info().name, engine::list_device_names().at(0));
}

TEST(VkCheck, NamesTheCallAndResult) {
  try {
    VK_CHECK(VK_ERROR_DEVICE_LOST);
    FAIL();
  } catch (const engine::VulkanError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("VK_ERROR_DEVICE_LOST"), std::string::npos) << message;
    EXPECT_NE(message.find("context_test.cpp"), std::string::npos) << message;
    EXPECT_EQ(e.result(), VK_ERROR_DEVICE_LOST);
  }
}

}  // namespace
}  // namespace likeness
