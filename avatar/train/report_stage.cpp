#include "avatar/train/report_stage.h"

#include <cmath>
#include <cstdio>

#include "avatar/capture/grid_corpus.h"
#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/hmm/model_file.h"
#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/speech/lexicon.h"
#include "avatar/train/model_files.h"
#include "avatar/common/plot.h"
#include "avatar/train/model_dir.h"
#include "avatar/train/phone_stage.h"
#include "avatar/train/report_alignment.h"
#include "avatar/train/report_figures.h"
#include "avatar/train/report_logs.h"
#include "avatar/train/report_markdown.h"

namespace likeness::train {
namespace {

namespace fs = std::filesystem;

// Checked up front so that the message says where the missing file comes from, before any
// figure is written.
void require(const fs::path& path, const std::string& origin) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec))
    throw Error("report stage: '" + path.string() + "' is missing (" + origin + ")");
}

std::string join_words(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

}  // namespace

ReportResult run_report_stage(const ReportOptions& options, const std::function<void(const std::string&)>& log) {
  const fs::path& model = options.model_dir;
  const fs::path& work = options.work_dir;
  const ModelDir files{model};
  const fs::path landmarks_path = files.landmarks(), basis_path = files.basis();
  const fs::path mono_path = files.monophones(), tied_path = files.tied();
  const fs::path alphas_path = work / "alphas.txt", track_path = work / "track_summary.txt";
  const fs::path motion_path = work / "motion_summary.txt", hmm_log_path = work / "hmm_log.txt";
  const fs::path times_path = work / "stage_times.txt";
  require(track_path, "written by the track stage: run it first");
  for (const auto& p : {landmarks_path, basis_path, alphas_path, motion_path})
    require(p, "written by the motion stage: run it first");
  for (const auto& p : {mono_path, tied_path, hmm_log_path}) require(p, "written by the hmm stage: run it first");

  ReportContent c;
  c.model_name = fs::absolute(model).lexically_normal().filename().string();
  if (c.model_name.empty()) c.model_name = fs::absolute(model).lexically_normal().parent_path().filename().string();
  c.model_dir = model.string();
  c.work_dir = work.string();
  c.track = load_track_log(track_path);
  c.motion = load_motion_log(motion_path);
  c.hmm = load_hmm_log(hmm_log_path);
  if (fs::exists(times_path)) c.times = load_stage_times(times_path);

  const LandmarkModel landmarks = load_landmark_model(landmarks_path);
  const int modes = int(landmarks.modes.cols());
  c.variances = landmarks.variances;
  c.total_variance = landmarks.total_variance;
  const motion::Basis basis = motion::load_basis(basis_path);
  if (int(basis.mode_count) != modes)
    throw Error(basis_path.string() + ": " + std::to_string(basis.mode_count) + " modes, but " + landmarks_path.string() +
                " has " + std::to_string(modes) + " (files of different runs?)");
  const hmm::ModelSet monophones = hmm::load_model_set(mono_path, 3 * modes);
  const hmm::ModelSet tied = hmm::load_model_set(tied_path, 3 * modes);
  const std::vector<ClipAlphas> alphas = load_alphas(alphas_path);
  if (alphas.empty()) throw Error(alphas_path.string() + ": no clips");
  if (alphas.front().alphas.cols() != modes)
    throw Error(alphas_path.string() + ": " + std::to_string(alphas.front().alphas.cols()) + " modes, but " +
                landmarks_path.string() + " has " + std::to_string(modes));

  // Counts from the model files themselves (the log may be older than a model copied in).
  c.monophones = int(monophones.hmms.size());
  c.monophone_states = int(monophones.states.size());
  for (const auto& [name, m] : tied.hmms)
    if (name.find_first_of("-+") != std::string::npos) ++c.tied_triphones;
  c.tied_pool_states = int(tied.states.size());
  c.trees = summarise_trees(tied, c.hmm.trees);

  // A typical alpha per mode: twice its RMS (the uncentred PCA's variance is the mean square),
  // signed as its mean so that the arrows point the way the face usually moves.
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(modes);
  for (const auto& a : alphas) {
    c.alpha_rows += size_t(a.alphas.rows());
    mean += a.alphas.colwise().sum().transpose();
  }
  c.alpha_clips = alphas.size();
  Eigen::VectorXd amplitudes(modes), share(modes);
  for (int k = 0; k < modes; ++k) {
    amplitudes[k] = 2.0 * std::sqrt(landmarks.variances[k]) * (mean[k] < 0 ? -1.0 : 1.0);
    share[k] = landmarks.total_variance > 0 ? landmarks.variances[k] / landmarks.total_variance : 0.0;
  }

  // The clip: the first dev clip the hmm stage held out (unseen by training), else the first.
  const ClipAlphas* clip = nullptr;
  for (const auto& id : c.hmm.dev_ids) {
    for (const auto& a : alphas)
      if (a.id == id) clip = &a;
    if (clip) break;
  }
  c.clip_role = "the first dev clip, not used in training";
  if (!clip) {
    clip = &alphas.front();
    c.clip_role = "the first clip of alphas.txt (the hmm log lists no dev clip it holds)";
  }
  c.clip_id = clip->id;
  const fs::path align_path = options.data_dir / "align" / (clip->id + ".align");
  require(align_path, "the align file of the report's clip, from the corpus given by --data");
  const std::vector<capture::AlignedWord> words = capture::load_align(align_path);
  const std::vector<std::string> spoken = capture::spoken_words(words);
  c.clip_words = join_words(spoken);
  const speech::Lexicon lexicon = speech::Lexicon::load(speech::Lexicon::default_path(), spoken);
  // Segmented training: the phones it trained on, from the phones stage's file with the model
  // folder's boundary corrections applied as the hmm stage applied them. Otherwise (the embedded
  // fallback) what the monophones make of the clip.
  const fs::path phones_path = options.work_dir / "phones" / (clip->id + ".phones");
  if (fs::exists(phones_path)) {
    AlignedPhones aligned = load_phone_file(phones_path);
    if (const fs::path table = ModelDir{model}.boundary_corrections_if_any(); !table.empty() && !aligned.words.empty())
      speech::BoundaryCorrections::load(table).apply(aligned.timing, aligned.words);
    c.clip = acoustic_segmentation(aligned.timing, words);
  } else {
    c.clip = segment_clip(monophones, clip->alphas, words, lexicon);
  }

  const fs::path figure_dir = model / "report";
  ReportResult result;
  result.clip_id = c.clip_id;
  const auto save = [&](const cv::Mat& image, const std::string& name, const std::string& caption) {
    const fs::path path = figure_dir / name;
    plot::save_png(image, path);
    result.figures.push_back(path);
    return ReportFigure{"report/" + name, caption};
  };
  c.variance = save(draw_variance_figure(landmarks.variances, landmarks.total_variance), "variance.png",
                    "Share of the landmark displacement variance per mode (bars) and for modes 1..k (line).");
  c.modes = save(draw_modes_figure(mesh::load_mesh(mesh::prototype_mesh_path()), basis, amplitudes, share),
                 "modes.png",
                 "Each mode psi_k on the prototype mesh: arrows at the 68 landmark vertices for alpha_k = twice its "
                 "RMS over the training frames, signed as its mean; each panel's magnification is in its title.");
  c.likelihood = save(draw_likelihood_figure(c.hmm.passes, c.hmm.dev_monophone_ll, c.hmm.dev_tied_ll), "likelihood.png",
                      "Log-likelihood per frame of the training clips after each re-estimation pass (Baum-Welch, or the uniform state alignment), by stage; squares: "
                      "the dev clips under the final monophone and tied-state sets.");
  c.alpha = save(draw_alpha_figure(c.clip_id, clip->alphas, options.alpha_modes_shown, c.clip.words, c.clip.phones),
                 "alpha.png",
                 "alpha_t of modes 1-" + std::to_string(std::min(options.alpha_modes_shown, modes)) + " for clip " +
                     c.clip_id + ", over its words (the corpus's align file) and its phones (" +
                     (c.clip.acoustic ? "the speech aligner on the clip's audio, the segments the HMMs were trained on"
                                      : "forced alignment with the monophone set") +
                     ").");

  result.report = model / "report.md";
  const std::string text = format_report(c);
  write_file_atomically(result.report, [&](std::ostream& out) { out << text; });
  log("report: " + result.report.string() + " with " + std::to_string(result.figures.size()) + " figures (clip " +
      c.clip_id + ")");
  return result;
}

}  // namespace likeness::train
