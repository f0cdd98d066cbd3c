#include "avatar/train/model_dir.h"

#include <cstdlib>

namespace likeness::train {

std::filesystem::path default_model_dir() {
  // The same rule as the prototype mesh (mesh.h): an installed build has no source tree.
  if (const char* dir = std::getenv("LIKENESS_DATA_DIR"); dir != nullptr && dir[0] != '\0')
    return std::filesystem::path(dir) / "models" / "grid-s1";
  return std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar" / "models" / "grid-s1";
}

}  // namespace likeness::train
