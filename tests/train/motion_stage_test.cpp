// The motion stage on planted tracks: a known face, two known modes with known alphas, and a
// random head similarity per frame. The stage must remove the head motion and recover the modes.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "avatar/mesh/mesh.h"
#include "avatar/motion/landmark_map.h"
#include "avatar/train/motion_stage.h"
#include "tests/support/expect_error.h"

namespace likeness::train {
namespace {

struct Planted {
  std::vector<ClipInput> clips;
  Eigen::MatrixXd modes;  // 136 x 2, orthonormal, zero on the stable points
  std::vector<Eigen::MatrixXd> alphas;
};

Planted plant(const mesh::Mesh& face, int clip_count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Matrix2Xd shape(2, 68);
  for (int i = 0; i < 68; ++i) {
    const auto p = face.positions[motion::ibug68_to_prototype()[size_t(i)]];
    shape.col(i) << 180 + 7.5 * p.x, 150 - 7.5 * p.y;  // a face in a 360x288 frame, y down
  }
  Planted out;
  out.modes = Eigen::MatrixXd::Zero(136, 2);
  for (int i : {5, 6, 7, 8, 9, 10, 11, 56, 57, 58, 65, 66, 67}) out.modes(2 * i + 1, 0) = 1.0;  // jaw down
  for (int i : {48, 60}) out.modes(2 * i, 1) = -1.0;                                           // corners out
  for (int i : {54, 64}) out.modes(2 * i, 1) = 1.0;
  out.modes.col(0).normalize();
  out.modes.col(1).normalize();
  const double iod = 7.5 * motion::prototype_iod(face);
  for (int c = 0; c < clip_count; ++c) {
    ClipInput clip;
    clip.id = "clip" + std::to_string(c);
    clip.track.clip_id = clip.id;
    clip.track.resize(75);
    Eigen::MatrixXd a(75, 2);
    for (int f = 0; f < 75; ++f) {
      const double speech = f >= 10 ? 1.0 : 0.0;  // rest before frame 10
      a(f, 0) = speech * 0.12 * std::abs(std::sin(0.3 * f + c));
      a(f, 1) = speech * 0.05 * std::sin(0.17 * f + 2 * c);
      const Eigen::VectorXd d = (out.modes * a.row(f).transpose()) * iod;
      Eigen::Matrix2Xd s = shape + Eigen::Map<const Eigen::Matrix2Xd>(d.data(), 2, 68);
      const double angle = 0.1 * n(rng), scale = 1.0 + 0.05 * n(rng);
      const Eigen::Vector2d shift(5 * n(rng), 5 * n(rng));
      s = ((scale * Eigen::Rotation2Dd(angle).toRotationMatrix() * s).colwise() + shift).eval();
      clip.track.status[size_t(f)] = capture::FrameStatus::kTracked;
      auto p = clip.track.frame(f);
      for (int i = 0; i < 68; ++i) p[size_t(2 * i)] = float(s(0, i)), p[size_t(2 * i + 1)] = float(s(1, i));
    }
    clip.words = {{0, 10000, "sil"}, {10000, 70000, "bin"}, {70000, 75000, "sil"}};
    out.alphas.push_back(a);
    out.clips.push_back(std::move(clip));
  }
  return out;
}

TEST(MotionStage, RecoversPlantedModesUnderHeadMotion) {
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  const Planted planted = plant(face, 6, 1);
  const MotionStageResult r = run_motion_stage(planted.clips, face, 2);
  EXPECT_GT(r.landmarks.explained(2), 0.995);
  // Modes match up to sign and order (order by variance: the jaw mode is the larger).
  EXPECT_GT(std::abs(r.landmarks.modes.col(0).dot(planted.modes.col(0))), 0.99);
  EXPECT_GT(std::abs(r.landmarks.modes.col(1).dot(planted.modes.col(1))), 0.99);
  // Alphas follow the planted ones (in IOD units) up to the sign of each mode.
  for (size_t c = 0; c < planted.clips.size(); ++c)
    for (int k = 0; k < 2; ++k) {
      const double sign = r.landmarks.modes.col(k).dot(planted.modes.col(k)) > 0 ? 1.0 : -1.0;
      const Eigen::VectorXd got = sign * r.clips[c].alphas.col(k), want = planted.alphas[c].col(k);
      EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 0.01) << "clip " << c << " mode " << k;
    }
  // The basis lives on the mesh: 2 modes + blink, 468 vertices.
  EXPECT_EQ(r.basis.mode_count, 2u);
  EXPECT_EQ(r.basis.blend_shape_count, 1u);
  EXPECT_EQ(r.basis.fields_xyz.size(), size_t(3) * 468 * 3);
}

// Only head motion, no articulation: after normalisation no displacement variance may remain
// (if the similarity removal failed, the head motion would be the largest mode).
TEST(MotionStage, HeadMotionAloneLeavesNothingToExplain) {
  const mesh::Mesh face = mesh::load_mesh(mesh::prototype_mesh_path());
  Planted planted = plant(face, 3, 2);
  // Every frame becomes a random similarity of the clip's first (rest) frame.
  for (auto& clip : planted.clips) {
    const Eigen::Matrix2Xd first = [&] {
      Eigen::Matrix2Xd m(2, 68);
      const auto p = clip.track.frame(0);
      for (int i = 0; i < 68; ++i) m.col(i) << p[size_t(2 * i)], p[size_t(2 * i + 1)];
      return m;
    }();
    std::mt19937 rng(4);
    std::normal_distribution<double> n(0.0, 1.0);
    for (int f = 0; f < 75; ++f) {
      const Eigen::Matrix2Xd s =
          ((1.0 + 0.05 * n(rng)) * Eigen::Rotation2Dd(0.1 * n(rng)).toRotationMatrix() * first).colwise() +
          Eigen::Vector2d(5 * n(rng), 5 * n(rng));
      auto p = clip.track.frame(f);
      for (int i = 0; i < 68; ++i) p[size_t(2 * i)] = float(s(0, i)), p[size_t(2 * i + 1)] = float(s(1, i));
    }
  }
  const MotionStageResult r = run_motion_stage(planted.clips, face, 2);
  EXPECT_LT(r.landmarks.total_variance, 1e-8) << "head motion leaked into the displacements";
}

}  // namespace
}  // namespace likeness::train

#include <filesystem>

#include "avatar/common/atomic_file.h"
#include "avatar/train/model_files.h"
#include "tests/support/replaced_once.h"

namespace likeness::train {
namespace {

TEST(ModelFiles, LandmarkModelAndAlphasRoundTrip) {
  const auto dir = std::filesystem::path(LIKENESS_TEST_OUTPUT_DIR) / "train";
  LandmarkModel m;
  m.reference = Eigen::Matrix2Xd::Random(2, 68);
  m.modes = Eigen::MatrixXd::Random(136, 3);
  m.variances = Eigen::Vector3d(3, 2, 1);
  m.total_variance = 7.0;
  save_landmark_model(m, dir / "landmarks.txt");
  const LandmarkModel back = load_landmark_model(dir / "landmarks.txt");
  EXPECT_LT((back.modes - m.modes).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((back.reference - m.reference).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_NEAR(back.explained(2), 5.0 / 7.0, 1e-12);

  std::vector<ClipAlphas> clips{{"bbaf2n", Eigen::MatrixXd::Random(75, 3)}, {"lgaz8p", Eigen::MatrixXd::Random(74, 3)}};
  save_alphas(clips, 3, dir / "alphas.txt");
  const auto loaded = load_alphas(dir / "alphas.txt");
  ASSERT_EQ(loaded.size(), 2u);
  EXPECT_EQ(loaded[1].id, "lgaz8p");
  EXPECT_LT((loaded[1].alphas - clips[1].alphas).cwiseAbs().maxCoeff(), 1e-5);

  // A truncated file is an error that names the file.
  std::string text = read_file(dir / "alphas.txt");
  text.resize(text.size() / 2);
  write_file_atomically(dir / "truncated.txt", [&](std::ostream& out) { out << text; });
  ASSERT_ERROR_CONTAINS(load_alphas(dir / "truncated.txt"), "truncated.txt");

  // More than the header counts is a damaged file too, not something to skip: a number more on
  // a frame, a frame more in a clip (read as the next clip's header), a clip more at the end.
  const auto damaged = [&](const std::string& from, const std::string& old, const std::string& with) {
    const std::string t = likeness::test::replaced_once(read_file(dir / from), old, with);
    write_file_atomically(dir / "damaged.txt", [&](std::ostream& out) { out << t; });
    return dir / "damaged.txt";
  };
  const std::string alphas = read_file(dir / "alphas.txt");
  const size_t frames_start = alphas.find("clip bbaf2n 75\n") + 15;
  const std::string first_frame = alphas.substr(frames_start, alphas.find('\n', frames_start) - frames_start);
  EXPECT_ERROR_CONTAINS(load_alphas(damaged("alphas.txt", first_frame, first_frame + " 1")),
                        "damaged.txt:5: unexpected '1' after 3 numbers for a frame's alphas");
  EXPECT_ERROR_CONTAINS(load_alphas(damaged("alphas.txt", "clip lgaz8p 74", "clip lgaz8p 74 extra")),
                        "unexpected 'extra' after 'clip ID FRAMES'");
  EXPECT_ERROR_CONTAINS(load_alphas(damaged("alphas.txt", "clip lgaz8p 74", "clip lgaz8p 73")),
                        "unexpected line after the last clip (2 counted)");
  EXPECT_ERROR_CONTAINS(load_landmark_model(damaged("landmarks.txt", "variances 3 2 1", "variances 3 2 1 0")),
                        "unexpected '0' after 3 variances");
  const std::string landmarks = read_file(dir / "landmarks.txt");
  std::string crlf;  // Windows line ends and blank lines between records read the same
  for (const char c : landmarks) crlf += c == '\n' ? std::string("\r\n \r\n") : std::string(1, c);
  EXPECT_LT((load_landmark_model(damaged("landmarks.txt", landmarks, crlf)).modes - m.modes).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_ERROR_CONTAINS(load_landmark_model(damaged("landmarks.txt", landmarks, landmarks + "mode 4\n")),
                        "unexpected line after mode 3");
  EXPECT_ERROR_CONTAINS(load_landmark_model(damaged("landmarks.txt", "points 68", "points 68 2")),
                        "unexpected '2' after 'points 68'");
}

}  // namespace
}  // namespace likeness::train
