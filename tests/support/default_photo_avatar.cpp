#include "tests/support/default_photo_avatar.h"

#include <filesystem>

#include "avatar/capture/shape_model.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/photo_file.h"

namespace likeness::test {

photo::Avatar build_default_photo_avatar() {
  namespace fs = std::filesystem;
  const photo::Photo photo = photo::load_photo(fs::path(LIKENESS_SOURCE_DIR) / "avatar/photo/default/astronaut.png");
  photo::BuildReport report;
  const auto model = capture::ShapeModel::load();
  const photo::FeaturePoints points = photo::detect_feature_points(photo, *model, "astronaut.png", report);
  const mesh::Mesh prototype = mesh::load_mesh(mesh::prototype_mesh_path());
  const motion::Basis basis =
      motion::load_basis(fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  return photo::build_avatar(photo, points, prototype, basis, photo::BuildSettings{}, report);
}

}  // namespace likeness::test
