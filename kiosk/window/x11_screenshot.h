#pragma once
// A screenshot of a window as the X server shows it (XGetImage), so tests can check what
// reached the display and not only what the swapchain held.
#include "avatar/common/image_io.h"

namespace likeness::window {

class GlfwWindow;

// The window's client area as RGBA (alpha 255), rows top-down. Waits for the X server to have
// handled every request sent so far (XSync), not for presents still queued in the driver.
// Throws likeness::Error when not on X11 or the window is not viewable.
RgbaImage screenshot_x11(const GlfwWindow& window);

}  // namespace likeness::window
