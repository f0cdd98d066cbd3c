#pragma once
// Where a rendered image lands inside a window of another shape: scaled uniformly to fit and
// centred, the rest left as bars (the face is never stretched or cropped).
#include <cstdint>

#include <vulkan/vulkan.h>

namespace likeness::window {

struct FitRect {
  int32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // half-open pixel bounds inside the target
};

// Both extents non-zero. The result lies inside `target` and touches two opposite edges.
FitRect fit_inside(VkExtent2D source, VkExtent2D target);

// True when the rectangle leaves no bars, i.e. the target need not be cleared first.
bool covers(const FitRect& rect, VkExtent2D target);

}  // namespace likeness::window
