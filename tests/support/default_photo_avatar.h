#pragma once
// The photo avatar a user gets by default, for the tests that render it: the bundled
// avatar/photo/default/astronaut.png through `likeness build`'s library path (load_photo -> dlib
// feature points -> build_avatar over the prototype mesh and the committed motion basis, with
// eyes and mouth). Loads dlib's 99.7 MB predictor (about 1 s): for golden tests, not unit tests.
#include "avatar/photo/avatar_package.h"

namespace likeness::test {

photo::Avatar build_default_photo_avatar();

}  // namespace likeness::test
