// The rest offset model (train/rest_offset.h) on planted samples: known linear maps from the
// photograph's coordinates to the clip offset and to its settling are recovered, offsets and
// settlings that do not depend on the photograph give no map (the negative controls), the
// settling's weight follows the speech, photographs outside the training range are refused, and
// the file (versions 1 and 2) round-trips and names what is wrong with a bad one.
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "avatar/common/atomic_file.h"
#include "avatar/speech/phone_timing.h"
#include "avatar/train/model_files.h"
#include "avatar/train/rest_offset.h"
#include "tests/support/expect_error.h"

namespace likeness::train {
namespace {

namespace fs = std::filesystem;
constexpr int kModes = 3;

std::vector<RestOffsetSample> planted(const Eigen::MatrixXd& map, const Eigen::VectorXd& constant, double noise,
                                      int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> photo(0.0, 0.2), jitter(0.0, noise);
  std::vector<RestOffsetSample> out;
  for (int i = 0; i < count; ++i) {
    RestOffsetSample s;
    s.photo = Eigen::VectorXd::NullaryExpr(kModes, [&] { return photo(rng); });
    s.offset = map * s.photo + constant + Eigen::VectorXd::NullaryExpr(kModes, [&] { return jitter(rng); });
    out.push_back(std::move(s));
  }
  return out;
}

Eigen::MatrixXd planted_map() {
  Eigen::MatrixXd m(kModes, kModes);
  m << -0.7, 0.1, 0.0,  //
      0.3, -0.5, 0.2,   //
      0.0, 0.0, -0.3;
  return m;
}

TEST(RestOffset, RecoversAPlantedMapAndConstant) {
  const Eigen::VectorXd constant = Eigen::Vector3d(0.02, -0.01, 0.005);
  const RestOffsetModel m = fit_rest_offset(planted(planted_map(), constant, 0.01, 400, 1), 1e-6);
  ASSERT_EQ(m.modes(), kModes);
  // weights rows are photo coordinates: the map's transpose, then the constant.
  EXPECT_LT((m.weights.topRows(kModes).transpose() - planted_map()).cwiseAbs().maxCoeff(), 0.02);
  EXPECT_LT((m.weights.row(kModes).transpose() - constant).cwiseAbs().maxCoeff(), 0.003);
  const Eigen::VectorXd photo = Eigen::Vector3d(0.1, -0.2, 0.05);
  const auto predicted = predict_rest_offset(m, photo);
  ASSERT_TRUE(predicted);
  EXPECT_LT((predicted->offset - (planted_map() * photo + constant)).cwiseAbs().maxCoeff(), 0.005);
  // No settling in the samples: none in the model, none predicted.
  EXPECT_EQ(m.settle_weights.size(), 0);
  EXPECT_EQ(predicted->settle, Eigen::VectorXd::Zero(kModes));
}

TEST(RestOffset, RecoversAPlantedSettlingBesideTheOffset) {
  // The settling follows another map of the photograph than the offset does; with it unrelated
  // to the photograph (the negative control) its map comes out flat.
  Eigen::MatrixXd settle_map(kModes, kModes);
  settle_map << 0.0, 0.0, -0.6,  //
      0.2, 0.0, 0.0,             //
      0.0, 0.4, 0.1;
  const Eigen::Vector3d settle_constant(-0.01, 0.02, 0.0);
  for (const bool related : {true, false}) {
    std::vector<RestOffsetSample> samples = planted(planted_map(), Eigen::VectorXd::Zero(kModes), 0.01, 400, 21);
    std::mt19937 rng(5);
    std::normal_distribution<double> unrelated(0.0, 0.1);
    for (auto& s : samples)
      s.settle = related ? Eigen::VectorXd(settle_map * s.photo + settle_constant)
                         : Eigen::VectorXd(Eigen::VectorXd::NullaryExpr(kModes, [&] { return unrelated(rng); }));
    const RestOffsetModel m = fit_rest_offset(samples, 1e-6);
    ASSERT_EQ(m.settle_weights.rows(), kModes + 1);
    EXPECT_LT((m.weights.topRows(kModes).transpose() - planted_map()).cwiseAbs().maxCoeff(), 0.02);
    const Eigen::VectorXd photo = Eigen::Vector3d(0.1, -0.2, 0.05);
    const auto predicted = predict_rest_offset(m, photo);
    ASSERT_TRUE(predicted);
    if (related) {
      EXPECT_LT((m.settle_weights.topRows(kModes).transpose() - settle_map).cwiseAbs().maxCoeff(), 1e-3);
      EXPECT_LT((predicted->settle - (settle_map * photo + settle_constant)).cwiseAbs().maxCoeff(), 1e-3);
    } else {
      EXPECT_LT(m.settle_weights.topRows(kModes).cwiseAbs().maxCoeff(), 0.1);  // the planted map reaches 0.6
    }
  }
}

TEST(RestOffset, TheSettlingIsFittedOnTheSamplesThatMeasuredOne) {
  // Clips that measured no settling (no spread of its weight) leave it empty: they must not pull
  // the map toward none, and with fewer than N + 2 that measured one there is no settling at all.
  std::vector<RestOffsetSample> samples = planted(planted_map(), Eigen::VectorXd::Zero(kModes), 0.01, 200, 31);
  for (size_t i = 0; i < samples.size(); ++i)
    if (i % 2 == 0) samples[i].settle = -0.5 * samples[i].photo;
  const RestOffsetModel half = fit_rest_offset(samples, 1e-6);
  ASSERT_EQ(half.settle_weights.rows(), kModes + 1);
  EXPECT_LT((half.settle_weights.topRows(kModes).transpose() + 0.5 * Eigen::MatrixXd::Identity(kModes, kModes))
                .cwiseAbs()
                .maxCoeff(),
            1e-3);
  for (size_t i = 0; i < samples.size(); ++i)
    if (i >= 8) samples[i].settle.resize(0);  // 4 left: fewer than N + 2 = 5
  EXPECT_EQ(fit_rest_offset(samples).settle_weights.size(), 0);
}

TEST(RestOffset, SettlingRunsFromTheFirstSpokenPhoneToTheLastOnesEnd) {
  speech::PhoneTiming t;
  t.phones = {{"SIL", 0, 0.0, 0.5}, {"B", 0, 0.5, 0.6}, {"SIL", 0, 0.6, 0.7}, {"IH", 1, 0.7, 1.5}, {"SIL", 0, 1.5, 2.0}};
  t.duration = 2.0;
  EXPECT_EQ(settle_weight(t, 0.0), 0.0);
  EXPECT_EQ(settle_weight(t, 0.5), 0.0);
  EXPECT_NEAR(settle_weight(t, 1.0), 0.5, 1e-12);  // a pause inside the speech does not stop it
  EXPECT_EQ(settle_weight(t, 1.5), 1.0);
  EXPECT_EQ(settle_weight(t, 3.0), 1.0);
  t.phones = {{"SIL", 0, 0.0, 2.0}};  // nothing spoken: nothing settles
  EXPECT_EQ(settle_weight(t, 1.9), 0.0);
}

TEST(RestOffset, TheDefaultRidgeRecoversModesOfVeryDifferentSpreadsAndAnUnshrunkConstant) {
  // Spreads 0.01, 0.2 and 1 around a mean far from zero: a ridge not scaled to each mode's spread
  // would flatten the narrow mode's weights, a shrunk constant would miss the planted one.
  std::mt19937 rng(11);
  std::normal_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d spread(0.01, 0.2, 1.0), centre(0.5, -0.3, 0.8), constant(0.05, -0.04, 0.03);
  std::vector<RestOffsetSample> samples;
  for (int i = 0; i < 300; ++i) {
    RestOffsetSample s;
    s.photo = centre + spread.cwiseProduct(Eigen::Vector3d(unit(rng), unit(rng), unit(rng)));
    s.offset = planted_map() * s.photo + constant;
    samples.push_back(std::move(s));
  }
  const RestOffsetModel m = fit_rest_offset(samples);
  EXPECT_LT((m.weights.topRows(kModes).transpose() - planted_map()).cwiseAbs().maxCoeff(), 0.01);
  EXPECT_LT((m.weights.row(kModes).transpose() - constant).cwiseAbs().maxCoeff(), 0.005);
  for (int k = 0; k < kModes; ++k) {
    EXPECT_NEAR(m.photo_sd[k], spread[k], 0.1 * spread[k]) << "mode " << k;  // a standard deviation
    EXPECT_NEAR(m.photo_mean[k], centre[k], 0.2 * spread[k]) << "mode " << k;
  }
}

TEST(RestOffset, OffsetsUnrelatedToThePhotographGiveNoMap) {
  // Negative control: the same spread of offsets, drawn independently of the photographs.
  const RestOffsetModel m = fit_rest_offset(planted(Eigen::MatrixXd::Zero(kModes, kModes), Eigen::VectorXd::Zero(kModes),
                                                    0.1, 400, 2));
  EXPECT_LT(m.weights.topRows(kModes).cwiseAbs().maxCoeff(), 0.1);  // the planted map's entries reach 0.7
  const auto predicted = predict_rest_offset(m, Eigen::Vector3d(0.2, 0.2, -0.2));
  ASSERT_TRUE(predicted);
  EXPECT_LT(predicted->offset.cwiseAbs().maxCoeff(), 0.03);  // what a 0.1 spread of offsets would give: up to 0.14
}

TEST(RestOffset, APhotographOutsideTheTrainingRangeIsLeftAlone) {
  const RestOffsetModel m = fit_rest_offset(planted(planted_map(), Eigen::VectorXd::Zero(kModes), 0.01, 200, 3));
  Eigen::VectorXd photo = m.photo_mean;
  EXPECT_TRUE(predict_rest_offset(m, photo));
  photo[1] += (m.max_z - 0.5) * m.photo_sd[1];
  EXPECT_TRUE(predict_rest_offset(m, photo));
  photo[1] = m.photo_mean[1] - (m.max_z + 0.5) * m.photo_sd[1];
  EXPECT_FALSE(predict_rest_offset(m, photo));
  photo[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(predict_rest_offset(m, photo));
  EXPECT_ERROR_CONTAINS(predict_rest_offset(m, Eigen::VectorXd::Zero(2)), "2 photo coordinates for a model of 3 modes");
}

TEST(RestOffset, BadTrainingSetsAreNamed) {
  EXPECT_ERROR_CONTAINS(fit_rest_offset({}), "no training clip");
  EXPECT_ERROR_CONTAINS(fit_rest_offset(planted(planted_map(), Eigen::VectorXd::Zero(kModes), 0.01, 4, 4)),
                        "4 training clips for 3 modes (at least 5 needed)");
  auto samples = planted(planted_map(), Eigen::VectorXd::Zero(kModes), 0.01, 20, 5);
  samples[7].offset = Eigen::VectorXd::Zero(2);
  EXPECT_ERROR_CONTAINS(fit_rest_offset(samples), "unequal sizes");
  samples = planted(planted_map(), Eigen::VectorXd::Zero(kModes), 0.01, 20, 6);
  for (auto& s : samples) s.photo[2] = 0.5;
  EXPECT_ERROR_CONTAINS(fit_rest_offset(samples), "mode 3 does not vary");
  samples = planted(planted_map(), Eigen::VectorXd::Zero(kModes), 0.01, 20, 8);
  samples[12].offset[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_ERROR_CONTAINS(fit_rest_offset(samples), "training sample 13 is not finite");
}

TEST(RestOffset, PhotoCoordinatesAreTheModesOfTheDeviationFromTheReference) {
  LandmarkModel lm;
  lm.reference = Eigen::Matrix2Xd::Random(2, 68);
  lm.modes = Eigen::MatrixXd::Zero(136, 2);
  lm.modes(10, 0) = 1.0;  // point 5, x
  lm.modes(11, 1) = 1.0;  // point 5, y
  Eigen::Matrix2Xd shape = lm.reference;
  EXPECT_LT(photo_coordinates(lm, shape).cwiseAbs().maxCoeff(), 1e-12);
  shape(0, 5) += 0.3;
  shape(1, 5) -= 0.1;
  shape(0, 6) += 0.5;  // not in the modes
  const Eigen::VectorXd c = photo_coordinates(lm, shape);
  EXPECT_NEAR(c[0], 0.3, 1e-12);
  EXPECT_NEAR(c[1], -0.1, 1e-12);
  EXPECT_ERROR_CONTAINS(photo_coordinates(lm, Eigen::Matrix2Xd::Zero(2, 10)), "10 points, the model 68");
}

TEST(RestOffsetFile, RoundTripsAndNamesABadFile) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "train" / "rest_offset";
  fs::create_directories(dir);
  const RestOffsetModel m = fit_rest_offset(planted(planted_map(), Eigen::Vector3d(0.01, 0, 0), 0.01, 50, 7));
  save_rest_offset(m, dir / "rest_offset.txt");
  const RestOffsetModel back = load_rest_offset(dir / "rest_offset.txt");
  EXPECT_LT((back.weights - m.weights).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((back.photo_sd - m.photo_sd).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(back.max_z, m.max_z);
  EXPECT_TRUE(back.fitted_to.empty());  // written as "-"
  RestOffsetModel tagged = m;
  tagged.fitted_to = "0123456789abcdef";
  save_rest_offset(tagged, dir / "tagged.txt");
  EXPECT_EQ(load_rest_offset(dir / "tagged.txt").fitted_to, "0123456789abcdef");

  const std::string good = read_file(dir / "rest_offset.txt");
  const auto bad = [&](const std::string& text) {
    std::ofstream(dir / "bad.txt") << text;
    return dir / "bad.txt";
  };
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad("likeness-landmarks 1\n")), "not a likeness-rest-offset file");
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad(good.substr(0, good.find("weights\n") + 8))), "file ends early");
  std::string text = good;
  text.replace(text.find("photo_sd ") + 9, 1, "-");
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad(text)), "photo_sd must be positive");
  text = good;
  text.replace(text.find("weights\n") + 8, 1, "nan ");
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad(text)), "bad.txt:8: expected 3 finite numbers");
  // More than the format holds: a number more on a line (photo_mean, a row of weights), a row
  // more of weights.
  text = good;
  text.replace(text.find("\nphoto_sd"), 0, " 0.5");
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad(text)), "bad.txt:4: unexpected '0.5' after 3 numbers after 'photo_mean'");
  text = good;
  text.replace(text.find("weights\n") + 8, 0, "0 0 0 0\n");
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad(text)), "bad.txt:8: unexpected '0' after 3 numbers for a row of weights");
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad(good + "1 2 3\n")), "unexpected line after the 4 rows of weights");
  EXPECT_NO_THROW(load_rest_offset(bad(good + "# a comment\n\n")));

  // With a settling: version 2, the settle_weights after the weights; a version-1 file (above)
  // loads without one, a version 2 without its block is refused.
  std::vector<RestOffsetSample> samples = planted(planted_map(), Eigen::Vector3d(0.01, 0, 0), 0.01, 50, 9);
  for (auto& s : samples) s.settle = -0.5 * s.photo;
  const RestOffsetModel settling = fit_rest_offset(samples);
  save_rest_offset(settling, dir / "settling.txt");
  const std::string v2 = read_file(dir / "settling.txt");
  EXPECT_EQ(v2.rfind("likeness-rest-offset 2\n", 0), 0u);
  const RestOffsetModel back2 = load_rest_offset(dir / "settling.txt");
  EXPECT_LT((back2.settle_weights - settling.settle_weights).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_EQ(back.settle_weights.size(), 0);
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad(v2.substr(0, v2.find("settle_weights")))), "ends early");
  EXPECT_ERROR_CONTAINS(load_rest_offset(bad("likeness-rest-offset 3\n")), "unsupported version");
}

TEST(FilesFingerprint, FollowsEveryFilesContentAndItsAbsence) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "train" / "fingerprint";
  fs::create_directories(dir);
  std::ofstream(dir / "a.txt") << "one";
  std::ofstream(dir / "b.txt") << "two";
  fs::remove(dir / "none.txt");
  const std::string base = files_fingerprint({dir / "a.txt", dir / "b.txt", dir / "none.txt"});
  EXPECT_EQ(base.size(), 16u);
  EXPECT_EQ(files_fingerprint({dir / "a.txt", dir / "b.txt", dir / "none.txt"}), base);
  EXPECT_NE(files_fingerprint({dir / "b.txt", dir / "a.txt", dir / "none.txt"}), base);  // order counts
  std::ofstream(dir / "none.txt") << "";
  EXPECT_NE(files_fingerprint({dir / "a.txt", dir / "b.txt", dir / "none.txt"}), base);  // empty is not absent
  fs::remove(dir / "none.txt");
  std::ofstream(dir / "b.txt") << "twO";
  EXPECT_NE(files_fingerprint({dir / "a.txt", dir / "b.txt", dir / "none.txt"}), base);
}

}  // namespace
}  // namespace likeness::train
