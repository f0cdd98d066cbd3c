#pragma once
// Where a trained model folder keeps its files (written by `likeness train`, read by synthesis,
// evaluation and the avatar builder), and where the committed models are.
#include <filesystem>

namespace likeness::train {

struct ModelDir {
  std::filesystem::path dir;
  std::filesystem::path basis() const { return dir / "motion_basis.txt"; }    // likeness-basis 1
  std::filesystem::path landmarks() const { return dir / "landmarks.txt"; }   // likeness-landmarks 1
  std::filesystem::path monophones() const { return dir / "hmm_monophone.txt"; }  // likeness-hmm 2
  std::filesystem::path tied() const { return dir / "hmm_tied.txt"; }         // likeness-hmm 2
};

// The committed GRID s1 models: `$LIKENESS_DATA_DIR/models/grid-s1` when that variable is set
// and not empty (installed builds), else the source tree's avatar/models/grid-s1.
std::filesystem::path default_model_dir();

}  // namespace likeness::train
