#pragma once
// Where a trained model folder keeps its files (written by `likeness train`, read by synthesis,
// evaluation and the avatar builder), and where the committed models are.
#include <filesystem>
#include <vector>

namespace likeness::train {

struct ModelDir {
  std::filesystem::path dir;
  std::filesystem::path basis() const { return dir / "motion_basis.txt"; }    // likeness-basis 1
  std::filesystem::path landmarks() const { return dir / "landmarks.txt"; }   // likeness-landmarks 1
  std::filesystem::path monophones() const { return dir / "hmm_monophone.txt"; }  // likeness-hmm 2
  std::filesystem::path tied() const { return dir / "hmm_tied.txt"; }         // likeness-hmm 2
  // likeness-boundary-corrections 1 (speech/boundary_corrections.h); optional
  std::filesystem::path boundary_corrections() const { return dir / "boundary_corrections.txt"; }
  // likeness-rest-offset 1 (train/rest_offset.h); optional, used by eval for the training speaker
  std::filesystem::path rest_offset() const { return dir / "rest_offset.txt"; }
  // The files a rest offset is fitted against (its fitted_to fingerprint covers them).
  std::vector<std::filesystem::path> rest_offset_inputs() const { return {landmarks(), tied(), boundary_corrections()}; }
  // That file where the folder has one (models trained before it existed have none), else empty.
  std::filesystem::path boundary_corrections_if_any() const {
    // A folder of that name is passed on too, so that loading it names the problem.
    return std::filesystem::exists(boundary_corrections()) ? boundary_corrections() : std::filesystem::path();
  }
};

// The committed GRID s1 models: `$LIKENESS_DATA_DIR/models/grid-s1` when that variable is set
// and not empty (installed builds), else the source tree's avatar/models/grid-s1.
std::filesystem::path default_model_dir();

}  // namespace likeness::train
