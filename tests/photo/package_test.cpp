// Points files, photo files and the avatar package: round trips and bad input.
#include <filesystem>
#include <fstream>

#include <optional>

#include <glm/vec3.hpp>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/photo/build_avatar.h"
#include "avatar/photo/face_fit.h"
#include "tests/support/expect_error.h"

namespace likeness::photo {
namespace {
namespace fs = std::filesystem;

fs::path out_dir(const std::string& name) {
  const fs::path d = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "photo" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const mesh::Mesh& prototype() {
  static const mesh::Mesh m = mesh::load_mesh(mesh::prototype_mesh_path());
  return m;
}

// Points of the prototype drawn into a 640 x 640 photo at 0.04 cm per pixel.
FeaturePoints prototype_points() {
  const PhotoFrame frame{640, 640, 0.04};
  FeaturePoints p;
  p.image_width = p.image_height = 640;
  p.source = "manual";
  const Eigen::MatrixX2d xy = prototype_feature_xy(prototype());
  for (int i = 0; i < kFeatureCount; ++i) p.xy.row(i) = frame.to_photo(Eigen::RowVector2d(xy.row(i)));
  return p;
}

TEST(FeaturePoints, JsonRoundTripAndBadFiles) {
  const FeaturePoints p = prototype_points();
  const FeaturePoints q = parse_points_json(format_points_json(p), "p.json");
  EXPECT_LT((q.xy - p.xy).cwiseAbs().maxCoeff(), 1e-3);
  EXPECT_EQ(q.image_width, 640u);
  std::string text = format_points_json(p);
  const auto without = [&](const std::string& name) {
    std::string t = text;
    const size_t at = t.find("\"" + name + "\"");
    const size_t end = t.find('\n', at);
    t.erase(at, end - at + 1);
    return t;
  };
  EXPECT_ERROR_CONTAINS(parse_points_json(without("nose_tip"), "p.json"), "missing: nose_tip");
  std::string outside = text;
  const size_t chin = outside.find("\"chin\": [");
  outside.replace(chin, outside.find('\n', chin) - chin, "\"chin\": [9999.0, 10.0],");
  EXPECT_ERROR_CONTAINS(parse_points_json(outside, "p.json"), "'chin'");
  std::string unknown = text;
  unknown.replace(unknown.find("\"chin\""), 6, "\"chinn\"");
  EXPECT_ERROR_CONTAINS(parse_points_json(unknown, "p.json"), "unknown point 'chinn'");
  EXPECT_ERROR_CONTAINS(parse_points_json("{\"format\": \"likeness-points\", \"version\": 2}", "p.json"), "version");
  EXPECT_ERROR_CONTAINS(parse_points_json("not json", "p.json"), "not valid JSON");
}

std::string encode(const cv::Mat& m, const std::string& ext) {
  std::vector<unsigned char> bytes;
  EXPECT_TRUE(cv::imencode(ext, m, bytes));
  return std::string(bytes.begin(), bytes.end());
}

TEST(PhotoFile, ColourModesSizesAndDamage) {
  cv::Mat colour(40, 60, CV_8UC3, cv::Scalar(10, 120, 200));
  Photo p = decode_photo(encode(colour, ".png"), "c.png");
  EXPECT_EQ(p.bgr.type(), CV_8UC3);
  EXPECT_TRUE(p.warnings.empty());
  cv::Mat grey(40, 60, CV_8UC1, cv::Scalar(90));
  p = decode_photo(encode(grey, ".png"), "g.png");
  EXPECT_EQ(p.bgr.channels(), 3);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("greyscale"), std::string::npos);
  cv::Mat alpha(40, 60, CV_8UC4, cv::Scalar(10, 120, 200, 128));
  p = decode_photo(encode(alpha, ".png"), "a.png");
  EXPECT_EQ(p.bgr.at<cv::Vec3b>(0, 0), cv::Vec3b(10, 120, 200));
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_NE(p.warnings[0].find("alpha"), std::string::npos);
  // A PNG whose header claims 20000 x 20000 is refused before decoding.
  std::string huge = encode(colour, ".png");
  const unsigned char size[8] = {0, 0, 0x4E, 0x20, 0, 0, 0x4E, 0x20};
  huge.replace(16, 8, reinterpret_cast<const char*>(size), 8);
  EXPECT_ERROR_CONTAINS(decode_photo(huge, "huge.png"), "20000x20000");
  const std::string jpeg = encode(colour, ".jpg");
  EXPECT_ERROR_CONTAINS(decode_photo(jpeg.substr(0, jpeg.size() / 2), "cut.jpg"), "truncated");
  const std::string png = encode(colour, ".png");
  EXPECT_ERROR_CONTAINS(decode_photo(png.substr(0, png.size() / 2), "cut.png"), "cut.png");
  EXPECT_ERROR_CONTAINS(decode_photo("hello, not an image", "t.png"), "not an image");
  EXPECT_ERROR_CONTAINS(decode_photo("", "e.png"), "empty");
}

TEST(PhotoFile, AppliesExifOrientation) {
  // A 60 x 40 JPEG, left half dark, with EXIF orientation 6 (rotate 90 degrees clockwise to
  // display): shown upright it is 40 x 60 with the dark half on top.
  cv::Mat m(40, 60, CV_8UC3, cv::Scalar(230, 230, 230));
  m(cv::Rect(0, 0, 30, 40)).setTo(cv::Scalar(20, 20, 20));
  std::string jpeg = encode(m, ".jpg");
  // APP1 "Exif\0\0", little-endian TIFF, one IFD entry: 0x0112 SHORT 1 = 6.
  const unsigned char tiff[] = {'I', 'I', 42, 0, 8, 0, 0, 0, 1, 0, 0x12, 0x01, 3, 0, 1, 0, 0, 0, 6, 0, 0, 0, 0, 0, 0, 0};
  std::string app1 = "Exif";
  app1 += std::string(2, '\0');
  app1.append(reinterpret_cast<const char*>(tiff), sizeof tiff);
  const size_t length = app1.size() + 2;
  std::string segment = "\xFF\xE1";
  segment += char(length >> 8);
  segment += char(length & 0xFF);
  jpeg.insert(2, segment + app1);
  const Photo p = decode_photo(jpeg, "exif.jpg");
  ASSERT_EQ(p.bgr.cols, 40);
  ASSERT_EQ(p.bgr.rows, 60);
  EXPECT_LT(p.bgr.at<cv::Vec3b>(5, 20)[0], 80);
  EXPECT_GT(p.bgr.at<cv::Vec3b>(55, 20)[0], 180);
}

Avatar small_avatar(bool with_parts) {
  cv::Mat photo(640, 640, CV_8UC3, cv::Scalar(120, 140, 170));
  cv::RNG rng(2);
  cv::Mat noise(photo.size(), CV_8UC3);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 60);
  photo += noise;
  Photo p{photo, {}};
  const motion::Basis basis =
      motion::load_basis(fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  BuildSettings settings;
  settings.eyes = settings.mouth = with_parts;
  BuildReport report;
  return build_avatar(p, prototype_points(), prototype(), basis, settings, report);
}

TEST(AvatarPackage, SavesLoadsAndValidates) {
  const Avatar a = small_avatar(true);
  ASSERT_TRUE(a.eyes.has_value());
  ASSERT_TRUE(a.mouth.has_value());
  const fs::path dir = out_dir("package") / "face.avatar";
  save_avatar(a, dir);
  const Avatar b = load_avatar(dir);
  EXPECT_EQ(b.mesh.vertex_count(), a.mesh.vertex_count());
  EXPECT_EQ(b.basis.vertex_count, a.mesh.vertex_count());
  EXPECT_EQ(b.face_vertex_count, 468u);
  EXPECT_NEAR(b.frame.cm_per_pixel, 0.04, 1e-9);
  EXPECT_NEAR((*b.eyes)[0].radius, (*a.eyes)[0].radius, 1e-6);
  EXPECT_EQ(b.mouth->mesh.vertex_sets.at("lower_teeth").size(), a.mouth->mesh.vertex_sets.at("lower_teeth").size());
  // The lower teeth follow the chin in the jaw mode; the upper ones do not move.
  const auto& mb = b.mouth->basis;
  const uint32_t lower = b.mouth->mesh.vertex_sets.at("lower_teeth")[0], upper = b.mouth->mesh.vertex_sets.at("upper_teeth")[0];
  EXPECT_NEAR(mb.fields_xyz[size_t(lower) * 3 + 1], b.basis.fields_xyz[152 * 3 + 1], 1e-6);
  EXPECT_NE(mb.fields_xyz[size_t(lower) * 3 + 1], 0.0f);
  EXPECT_EQ(mb.fields_xyz[size_t(upper) * 3 + 1], 0.0f);

  // Rebuilding over it swaps in place; a damaged manifest is refused with its line.
  save_avatar(small_avatar(false), dir);
  EXPECT_FALSE(load_avatar(dir).eyes.has_value());
  std::string manifest = read_file(dir / "avatar.txt");
  const std::string good = manifest;
  manifest.replace(manifest.find("face_vertices 468"), 17, "face_vertices 99999");
  write_file_atomically(dir / "avatar.txt", [&](std::ostream& o) { o << manifest; });
  EXPECT_ERROR_CONTAINS(load_avatar(dir), "face_vertices 99999");
  write_file_atomically(dir / "avatar.txt", [&](std::ostream& o) { o << good.substr(0, good.find("basis")); });
  EXPECT_ERROR_CONTAINS(load_avatar(dir), "truncated");
  write_file_atomically(dir / "avatar.txt", [&](std::ostream& o) { o << good; });
  fs::remove(dir / "basis.txt");
  EXPECT_ERROR_CONTAINS(load_avatar(dir), "basis.txt");
  // A folder that is not a package is never overwritten.
  const fs::path other = out_dir("package-other");
  std::ofstream(other / "keep.txt") << "mine";
  EXPECT_ERROR_CONTAINS(save_avatar(a, other), "not an avatar package");
  EXPECT_TRUE(fs::exists(other / "keep.txt"));
  // No temporary folders are left behind.
  for (const auto& e : fs::directory_iterator(dir.parent_path()))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
}

TEST(AvatarPackage, RefusesPointsForAnotherPhoto) {
  cv::Mat photo(300, 300, CV_8UC3, cv::Scalar(100));
  BuildReport report;
  const motion::Basis basis =
      motion::load_basis(fs::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1/motion_basis.txt");
  EXPECT_ERROR_CONTAINS(build_avatar(Photo{photo, {}}, prototype_points(), prototype(), basis, {}, report),
                        "640x640 image but the photo is 300x300");
}


// Front-most face depth over (x, y), computed here independently of the builder.
std::optional<double> front_depth(const mesh::Mesh& face, double x, double y) {
  std::optional<double> best;
  for (const auto& t : face.triangles) {
    const glm::dvec3 a(face.positions[t[0]]), b(face.positions[t[1]]), c(face.positions[t[2]]);
    const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    if (std::abs(area) < 1e-12) continue;
    const double u = ((b.x - x) * (c.y - y) - (c.x - x) * (b.y - y)) / area;
    const double v = ((c.x - x) * (a.y - y) - (a.x - x) * (c.y - y)) / area;
    const double w = 1.0 - u - v;
    if (u < 0 || v < 0 || w < 0) continue;
    const double z = u * a.z + v * b.z + w * c.z;
    if (!best || z > *best) best = z;
  }
  return best;
}

TEST(MouthInterior, StaysBehindTheFaceSurface) {
  // The cavity is wider and deeper than the lip opening; where the face surface covers a mouth
  // vertex the vertex must be behind it, or it shows through the skin as a dark patch.
  const Avatar a = small_avatar(true);
  ASSERT_TRUE(a.mouth.has_value());
  int covered = 0;
  for (const glm::vec3& p : a.mouth->mesh.positions)
    if (const auto z = front_depth(a.mesh, p.x, p.y)) {
      ++covered;
      EXPECT_LE(p.z, *z - 0.3 + 1e-4) << "mouth vertex at " << p.x << ", " << p.y;
    }
  EXPECT_GT(covered, 20);  // the check really runs over the cheeks and chin
}

}  // namespace
}  // namespace likeness::photo
