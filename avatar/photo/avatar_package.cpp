#include "avatar/photo/avatar_package.h"

#include <cmath>
#include <fcntl.h>
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <system_error>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/word_line_reader.h"

namespace likeness::photo {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifest = "avatar.txt";
const char* const kEyeSide[2] = {"right", "left"};

bool finite3(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string format_manifest(const Avatar& a) {
  std::ostringstream out;
  out.precision(9);
  out << "likeness-avatar 1\n"
      << "photo " << a.frame.width << " " << a.frame.height << "\n"
      << "cm_per_pixel " << a.frame.cm_per_pixel << "\n"
      << "face_vertices " << a.face_vertex_count << "\n"
      << "mesh mesh.mesh\nbasis basis.txt\ntexture texture.png\npoints points.json\n";
  if (a.eyes) {
    for (int e = 0; e < 2; ++e) {
      const Eyeball& eye = (*a.eyes)[size_t(e)];
      out << "eye " << kEyeSide[e] << " " << eye.centre.x() << " " << eye.centre.y() << " " << eye.centre.z() << " "
          << eye.radius << " " << eye.iris_radius << " " << kEyeSide[e] << "_eye.png\n";
    }
  }
  if (a.mouth) out << "mouth mouth.mesh mouth.basis\n";
  out << "end\n";
  return out.str();
}

// A file name inside the package: one plain name, no folders.
fs::path inside(const fs::path& folder, const std::string& name, WordLineReader& in) {
  if (name.empty() || name.find('/') != std::string::npos || name == "." || name == "..")
    in.fail("'" + name + "' is not a plain file name inside the package");
  return folder / name;
}

}  // namespace

void validate_avatar(const Avatar& a, const std::string& source_name) {
  const auto fail = [&](const std::string& why) { throw Error(source_name + ": " + why); };
  if (a.frame.width == 0 || a.frame.height == 0) fail("the photo size is zero");
  if (!(a.frame.cm_per_pixel > 0.0) || !std::isfinite(a.frame.cm_per_pixel)) fail("cm_per_pixel is not positive");
  mesh::validate_mesh(a.mesh, source_name + ": mesh");
  if (a.face_vertex_count == 0 || a.face_vertex_count > a.mesh.vertex_count())
    fail("face_vertices " + std::to_string(a.face_vertex_count) + " does not fit the mesh's " +
         std::to_string(a.mesh.vertex_count()) + " vertices");
  if (a.basis.vertex_count != a.mesh.vertex_count())
    fail("the basis has " + std::to_string(a.basis.vertex_count) + " vertices but the mesh has " +
         std::to_string(a.mesh.vertex_count()));
  if (a.basis.mode_count == 0) fail("the basis has no modes");
  if (a.texture.width != a.frame.width || a.texture.height != a.frame.height)
    fail("the texture is " + std::to_string(a.texture.width) + "x" + std::to_string(a.texture.height) +
         " but the photo was " + std::to_string(a.frame.width) + "x" + std::to_string(a.frame.height));
  if (a.points.image_width != a.frame.width || a.points.image_height != a.frame.height)
    fail("the feature points are for a " + std::to_string(a.points.image_width) + "x" +
         std::to_string(a.points.image_height) + " image, not the photo's size");
  validate_feature_points(a.points, source_name + ": points");
  if (a.eyes) {
    for (int e = 0; e < 2; ++e) {
      const Eyeball& eye = (*a.eyes)[size_t(e)];
      const std::string side = kEyeSide[e];
      if (!finite3(eye.centre) || !(eye.radius > 0.0) || !std::isfinite(eye.radius))
        fail("the " + side + " eyeball's centre or radius is invalid");
      if (!(eye.iris_radius > 0.0) || !(eye.iris_radius < eye.radius)) fail("the " + side + " iris radius is invalid");
      if (eye.texture.empty() || eye.texture.width != eye.texture.height)
        fail("the " + side + " eyeball texture must be square and not empty");
    }
  }
  if (a.mouth) {
    mesh::validate_mesh(a.mouth->mesh, source_name + ": mouth mesh");
    for (const char* set : {"cavity", "upper_teeth", "lower_teeth"})
      if (!a.mouth->mesh.vertex_sets.count(set)) fail(std::string("the mouth mesh has no set '") + set + "'");
    if (a.mouth->basis.vertex_count != a.mouth->mesh.vertex_count())
      fail("the mouth basis does not match the mouth mesh's vertex count");
    if (a.mouth->basis.mode_count != a.basis.mode_count || a.mouth->basis.blend_shape_count != a.basis.blend_shape_count)
      fail("the mouth basis's fields differ from the face basis's");
  }
}

void save_avatar(const Avatar& a, const fs::path& folder_in) {
  validate_avatar(a, folder_in.string());
  const fs::path folder = fs::absolute(folder_in);
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder) || !fs::exists(folder / kManifest))
      throw Error("cannot write avatar '" + folder_in.string() +
                  "': it exists and is not an avatar package (not overwriting it)");
  }
  const fs::path parent = folder.parent_path();
  std::string pattern = (parent / ("." + folder.filename().string() + ".tmp-XXXXXX")).string();
  if (mkdtemp(pattern.data()) == nullptr)
    throw Error("cannot write avatar '" + folder_in.string() + "': cannot create a folder in '" + parent.string() + "'");
  const fs::path temp(pattern);
  // mkdtemp makes the folder private (0700); a package gets the usual permissions.
  const mode_t mask = umask(0);
  umask(mask);
  chmod(temp.c_str(), 0777 & ~mask);
  try {
    mesh::save_mesh(a.mesh, temp / "mesh.mesh");
    motion::save_basis(a.basis, temp / "basis.txt");
    save_png(a.texture, temp / "texture.png");
    save_points_json(a.points, temp / "points.json");
    if (a.eyes)
      for (int e = 0; e < 2; ++e) save_png((*a.eyes)[size_t(e)].texture, temp / (std::string(kEyeSide[e]) + "_eye.png"));
    if (a.mouth) {
      mesh::save_mesh(a.mouth->mesh, temp / "mouth.mesh");
      motion::save_basis(a.mouth->basis, temp / "mouth.basis");
    }
    // The manifest last: a folder with a manifest is complete.
    const std::string manifest = format_manifest(a);
    write_file_atomically(temp / kManifest, [&](std::ostream& out) { out << manifest; });
    if (fs::exists(folder)) {
      // Swap the old package out in one step, then remove it from its temporary name.
      if (renameat2(AT_FDCWD, temp.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) != 0)
        throw Error("cannot replace avatar '" + folder_in.string() + "': rename failed");
    } else {
      fs::rename(temp, folder);
      return;
    }
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(temp, ec);
    throw Error("cannot write avatar '" + folder_in.string() + "': " + e.what());
  } catch (...) {
    fs::remove_all(temp, ec);
    throw;
  }
  fs::remove_all(temp, ec);  // now the previous package
}

Avatar load_avatar(const fs::path& folder) {
  const fs::path manifest_path = folder / kManifest;
  if (!fs::is_directory(folder)) throw Error("cannot load avatar '" + folder.string() + "': not a folder");
  if (!fs::exists(manifest_path))
    throw Error("cannot load avatar '" + folder.string() + "': no avatar.txt (not an avatar package, or incomplete)");
  WordLineReader in(read_file(manifest_path), manifest_path.string());
  Avatar a;
  in.line("likeness-avatar");
  in.expect_words(2, "magic and version");
  if (in.words()[1] != "1") in.fail("unsupported avatar version " + in.words()[1] + " (this program reads 1)");
  in.line("photo");
  in.expect_words(3, "photo W H");
  a.frame.width = uint32_t(in.integer(1, 1, 100000, "photo width"));
  a.frame.height = uint32_t(in.integer(2, 1, 100000, "photo height"));
  in.line("cm_per_pixel");
  in.expect_words(2, "cm_per_pixel S");
  a.frame.cm_per_pixel = in.real(1, "cm_per_pixel");
  in.line("face_vertices");
  in.expect_words(2, "face_vertices N");
  a.face_vertex_count = uint32_t(in.integer(1, 1, 10000000, "face vertex count"));
  in.line("mesh");
  in.expect_words(2, "mesh FILE");
  a.mesh = mesh::load_mesh(inside(folder, in.words()[1], in));
  in.line("basis");
  in.expect_words(2, "basis FILE");
  a.basis = motion::load_basis(inside(folder, in.words()[1], in));
  in.line("texture");
  in.expect_words(2, "texture FILE");
  a.texture = load_image_rgba(inside(folder, in.words()[1], in));
  in.line("points");
  in.expect_words(2, "points FILE");
  a.points = load_points_json(inside(folder, in.words()[1], in));
  for (;;) {
    const auto& w = in.line("");
    if (w[0] == "end") break;
    if (w[0] == "eye") {
      in.expect_words(8, "eye SIDE X Y Z RADIUS IRIS FILE");
      const int e = w[1] == "right" ? 0 : w[1] == "left" ? 1 : -1;
      if (e < 0) in.fail("eye side must be right or left, not '" + w[1] + "'");
      if (!a.eyes) a.eyes.emplace();
      Eyeball& eye = (*a.eyes)[size_t(e)];
      if (!eye.texture.empty()) in.fail("the " + w[1] + " eye is listed twice");
      eye.centre = Eigen::Vector3d(in.real(2, "eye x"), in.real(3, "eye y"), in.real(4, "eye z"));
      eye.radius = in.real(5, "eyeball radius");
      eye.iris_radius = in.real(6, "iris radius");
      eye.texture = load_image_rgba(inside(folder, w[7], in));
    } else if (w[0] == "mouth") {
      in.expect_words(3, "mouth MESH BASIS");
      MouthInterior mouth;
      mouth.mesh = mesh::load_mesh(inside(folder, w[1], in));
      mouth.basis = motion::load_basis(inside(folder, w[2], in));
      a.mouth = std::move(mouth);
    } else {
      in.fail("unknown record '" + w[0] + "'");
    }
  }
  if (a.eyes && ((*a.eyes)[0].texture.empty() || (*a.eyes)[1].texture.empty()))
    throw Error(manifest_path.string() + ": only one eye is listed");
  validate_avatar(a, folder.string());
  return a;
}

}  // namespace likeness::photo
