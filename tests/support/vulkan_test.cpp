#include "tests/support/vulkan_test.h"

namespace likeness::test {

engine::Context& shared_context() {
  // Validation is required: a test run without the layer would pass blind.
  static std::unique_ptr<engine::Context> context = [] {
    engine::ContextOptions options;
    options.validation = engine::Validation::Required;
    return std::make_unique<engine::Context>(options);
  }();
  return *context;
}

}  // namespace likeness::test
