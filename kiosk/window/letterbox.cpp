#include "kiosk/window/letterbox.h"

#include <cassert>

namespace likeness::window {

FitRect fit_inside(VkExtent2D source, VkExtent2D target) {
  assert(source.width && source.height && target.width && target.height);
  // Integer arithmetic (64-bit products) so equal aspect ratios give an exact full cover.
  const uint64_t sw = source.width, sh = source.height, tw = target.width, th = target.height;
  uint64_t w = tw, h = th;
  if (tw * sh <= th * sw)
    h = (sh * tw + sw / 2) / sw;  // width-limited: bars above and below
  else
    w = (sw * th + sh / 2) / sh;  // height-limited: bars left and right
  if (w == 0) w = 1;
  if (h == 0) h = 1;
  FitRect rect;
  rect.x0 = static_cast<int32_t>((tw - w) / 2);
  rect.y0 = static_cast<int32_t>((th - h) / 2);
  rect.x1 = rect.x0 + static_cast<int32_t>(w);
  rect.y1 = rect.y0 + static_cast<int32_t>(h);
  return rect;
}

bool covers(const FitRect& rect, VkExtent2D target) {
  return rect.x0 == 0 && rect.y0 == 0 && rect.x1 == static_cast<int32_t>(target.width) &&
         rect.y1 == static_cast<int32_t>(target.height);
}

}  // namespace likeness::window
