// The committed GRID s1 models load, have the paper's shape, and answer for every English phone.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "avatar/hmm/model_file.h"
#include "avatar/hmm/tree_lookup.h"
#include "avatar/motion/basis_file.h"
#include "avatar/speech/phone_set.h"
#include "avatar/train/model_dir.h"
#include "avatar/train/model_files.h"

namespace likeness::train {
namespace {

const std::filesystem::path kModels = std::filesystem::path(LIKENESS_SOURCE_DIR) / "avatar/models/grid-s1";

TEST(CommittedModels, MotionModelHasNineModesAndABlink) {
  const motion::Basis basis = motion::load_basis(kModels / "motion_basis.txt");
  EXPECT_EQ(basis.vertex_count, 468u);
  EXPECT_EQ(basis.mode_count, 9u);
  EXPECT_EQ(basis.blend_shape_count, 1u);
  EXPECT_EQ(basis.names.back(), "blink");
  const LandmarkModel landmarks = load_landmark_model(kModels / "landmarks.txt");
  EXPECT_GT(landmarks.explained(9), 0.93);  // data.md measured 93.5% for all 68 points
  EXPECT_LT(landmarks.explained(3), landmarks.explained(9));
}

TEST(CommittedModels, RestOffsetMatchesTheModesAndTakesTheSpeakersMeanFace) {
  const LandmarkModel landmarks = load_landmark_model(kModels / "landmarks.txt");
  const RestOffsetModel rest = load_rest_offset(kModels / "rest_offset.txt");
  ASSERT_EQ(rest.modes(), 9);
  // Fitted to the committed landmarks, tied set and corrections (a retrain that forgot the rest
  // stage would leave a stale one, which eval refuses).
  EXPECT_EQ(rest.fitted_to, files_fingerprint(ModelDir{kModels}.rest_offset_inputs()));
  // The speaker's mean face is inside the training photographs' range; a face stretched far
  // along the first mode (another person, or a bad detection) is not.
  EXPECT_TRUE(predict_rest_offset(rest, photo_coordinates(landmarks, landmarks.reference)));
  Eigen::Matrix2Xd stretched = landmarks.reference;
  const Eigen::VectorXd shift = landmarks.modes.col(0) * (rest.photo_mean[0] + 8.0 * rest.photo_sd[0]);
  stretched += Eigen::Map<const Eigen::Matrix2Xd>(shift.data(), 2, 68);
  EXPECT_FALSE(predict_rest_offset(rest, photo_coordinates(landmarks, stretched)));
}

TEST(CommittedModels, TiedSetAnswersForEveryPhoneInAnyContext) {
  const hmm::ModelSet tied = hmm::load_model_set(kModels / "hmm_tied.txt", 27);
  EXPECT_FALSE(tied.trees.empty());
  const hmm::ModelSet mono = hmm::load_model_set(kModels / "hmm_monophone.txt", 27);
  // GRID never says these; they must still get states (phonetic-class backoff through the trees).
  for (const char* unseen : {"ER1", "ER0", "NG", "OY", "SH", "UH", "ZH"})
    EXPECT_EQ(mono.hmms.count(unseen), 0u) << unseen << " was expected to be absent from GRID";
  const char* contexts[] = {"SIL", "B", "AA1", "S", "IY0", "ZH"};
  for (const auto& unit : speech::all_units())
    for (const char* left : contexts)
      for (const char* right : contexts) {
        const std::string name = std::string(left) + "-" + unit + "+" + right;  // SIL has contexts too
        const hmm::ResolvedModel r = hmm::resolve_model(tied, name);
        ASSERT_EQ(r.states.size(), unit == "SIL" ? 5u : 3u) << name;
        for (int s : r.states) ASSERT_TRUE(s >= 0 && size_t(s) < tied.states.size()) << name;
      }
}

// Negative control: a name that is not an English phone is an error, not a silent default.
TEST(CommittedModels, NonPhonesAreRefused) {
  const hmm::ModelSet tied = hmm::load_model_set(kModels / "hmm_tied.txt", 27);
  EXPECT_THROW(hmm::resolve_model(tied, "QQ"), std::runtime_error);
}

}  // namespace
}  // namespace likeness::train
