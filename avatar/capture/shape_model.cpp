#include "avatar/capture/shape_model.h"

#include <dlib/serialize.h>

#include <fstream>
#include <system_error>

#include "avatar/capture/clip_track.h"
#include "avatar/capture/shape_model_impl.h"
#include "avatar/common/error.h"

namespace likeness::capture {

ShapeModel::ShapeModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ShapeModel::~ShapeModel() = default;

std::shared_ptr<const ShapeModel> ShapeModel::load(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error("shape model '" + path.string() +
                "' not found (Debian's libdlib-data installs the default one)");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("shape model '" + path.string() + "' cannot be read");
  auto impl = std::make_unique<Impl>();
  try {
    // dlib::shape_predictor's serialisation, version 1.
    int version = 0;
    dlib::deserialize(version, in);
    if (version != 1)
      throw Error("shape model '" + path.string() + "' has format version " +
                  std::to_string(version) + ", not dlib's shape_predictor version 1");
    dlib::deserialize(impl->initial_shape, in);
    dlib::deserialize(impl->forests, in);
    dlib::deserialize(impl->anchor_idx, in);
    dlib::deserialize(impl->deltas, in);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // dlib::serialization_error, or bad_alloc on garbage sizes
    throw Error("shape model '" + path.string() + "' is not a dlib shape predictor: " + e.what());
  }
  if (impl->num_parts() != unsigned(kPointCount) || impl->forests.size() != impl->anchor_idx.size() ||
      impl->forests.size() != impl->deltas.size())
    throw Error("shape model '" + path.string() + "' predicts " +
                std::to_string(impl->num_parts()) + " points in " +
                std::to_string(impl->forests.size()) + " levels; expected " +
                std::to_string(kPointCount) + " points and consistent levels");
  return std::make_shared<const ShapeModel>(std::move(impl));
}

}  // namespace likeness::capture
