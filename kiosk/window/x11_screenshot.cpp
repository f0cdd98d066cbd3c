#include "kiosk/window/x11_screenshot.h"

#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
// Xlib defines macros such as None, Bool and Status: this file includes nothing after it.

#include <string>

#include "avatar/common/error.h"
#include "kiosk/window/glfw_window.h"

namespace likeness::window {
namespace {

// Xlib's default handler exits the process on an X error (a window that is not viewable makes
// XGetImage fail with BadMatch); count errors instead and report them as likeness::Error.
int g_x_errors = 0;
int count_x_error(Display*, XErrorEvent*) {
  ++g_x_errors;
  return 0;
}

// Position of the lowest set bit and the width of the field, to pull one channel out of a pixel.
struct Channel {
  int shift = 0;
  unsigned long max = 0;
};
Channel channel(unsigned long mask) {
  Channel c;
  if (!mask) return c;
  while (!((mask >> c.shift) & 1UL)) ++c.shift;
  c.max = mask >> c.shift;
  return c;
}
uint8_t to_8bit(unsigned long pixel, const Channel& c) {
  if (!c.max) return 0;
  return static_cast<uint8_t>((((pixel >> c.shift) & c.max) * 255UL + c.max / 2) / c.max);
}

}  // namespace

RgbaImage screenshot_x11(const GlfwWindow& window) {
  Display* display = glfwGetX11Display();
  const ::Window x_window = glfwGetX11Window(window.handle());
  if (!display || !x_window) throw Error("window screenshots need an X11 window");
  int width = 0, height = 0;
  glfwGetFramebufferSize(window.handle(), &width, &height);
  if (width <= 0 || height <= 0) throw Error("the window has no area to capture");

  XSync(display, False);
  g_x_errors = 0;
  auto* previous = XSetErrorHandler(count_x_error);
  XImage* image = XGetImage(display, x_window, 0, 0, static_cast<unsigned>(width), static_cast<unsigned>(height),
                            AllPlanes, ZPixmap);
  XSync(display, False);  // deliver any error from XGetImage before the handler goes back
  XSetErrorHandler(previous);
  if (!image || g_x_errors)
    throw Error("XGetImage of the window failed (" + std::to_string(g_x_errors) +
                " X errors): is the window mapped and on screen?");

  const Channel r = channel(image->red_mask), g = channel(image->green_mask), b = channel(image->blue_mask);
  RgbaImage result;
  result.width = static_cast<uint32_t>(image->width);
  result.height = static_cast<uint32_t>(image->height);
  result.pixels.resize(size_t(result.width) * result.height * 4);
  for (int y = 0; y < image->height; ++y)
    for (int x = 0; x < image->width; ++x) {
      const unsigned long pixel = XGetPixel(image, x, y);
      uint8_t* out = &result.pixels[(size_t(y) * result.width + size_t(x)) * 4];
      out[0] = to_8bit(pixel, r);
      out[1] = to_8bit(pixel, g);
      out[2] = to_8bit(pixel, b);
      out[3] = 255;  // an X window has no alpha to read
    }
  XDestroyImage(image);
  return result;
}

}  // namespace likeness::window
