#pragma once
// What the interactive tools receive from a window: mouse and key events in the canvas's own
// pixels. Plain data with no GLFW in it, so the editing logic is tested without a window by
// feeding it these.
#include <cstdint>

namespace likeness::ui {

// The keys the tools use; everything else arrives as Other (and is ignored).
enum class Key { Other, Left, Right, Up, Down, Enter, Escape, Backspace, Tab, S, Z, N, R };

// Modifier bits (GLFW's values, so the window passes them through unchanged).
constexpr int kShift = 0x0001;
constexpr int kControl = 0x0002;

struct UiEvent {
  enum class Type { MouseDown, MouseUp, MouseMove, KeyDown, Resized, Close };
  Type type = Type::MouseMove;
  double x = 0, y = 0;  // canvas pixels (mouse events): the pointer, even for KeyDown
  int button = 0;       // 0 left, 1 right, 2 middle
  Key key = Key::Other;
  int mods = 0;
  bool repeat = false;  // a key held down (auto-repeat)
};

inline UiEvent mouse_event(UiEvent::Type type, double x, double y, int mods = 0, int button = 0) {
  UiEvent e;
  e.type = type;
  e.x = x;
  e.y = y;
  e.mods = mods;
  e.button = button;
  return e;
}

inline UiEvent key_event(Key key, int mods = 0, bool repeat = false) {
  UiEvent e;
  e.type = UiEvent::Type::KeyDown;
  e.key = key;
  e.mods = mods;
  e.repeat = repeat;
  return e;
}

}  // namespace likeness::ui
