#include "avatar/train/report_markdown.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <sstream>

#include "avatar/hmm/triphones.h"

namespace likeness::train {
namespace {

std::string fixed(double v, int decimals) {
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals, v);
  return text;
}

std::string general(double v) {
  char text[48];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// Markdown table cells must not contain '|' or a newline.
std::string cell(std::string text) {
  for (char& c : text)
    if (c == '|' || c == '\n') c = ' ';
  return text;
}

// A bullet list of problems, the first `limit` of them: a corpus with thousands of bad files
// should not bury the report.
void problems(std::ostream& out, const std::string& title, const std::vector<std::string>& items, size_t limit = 20) {
  if (items.empty()) return;
  out << '\n' << title << ":\n\n";
  for (size_t i = 0; i < std::min(limit, items.size()); ++i) out << "- " << items[i] << '\n';
  if (items.size() > limit) out << "- ... and " << items.size() - limit << " more (WORK/track_summary.txt)\n";
}

void figure(std::ostream& out, const ReportFigure& f) {
  out << "\n![" << f.caption << "](" << f.file << ")\n\n" << f.caption << '\n';
}

void data_section(std::ostream& out, const ReportContent& c) {
  const TrackLog& t = c.track;
  out << "\n## Data\n\n| | |\n|---|---|\n"
      << "| clips listed | " << t.clips_listed << " |\n"
      << "| corpus errors (bad or unpaired files, not listed) | " << t.corpus_errors.size() << " |\n"
      << "| clips tracked | " << t.tracked << " |\n"
      << "| clips dropped | " << t.dropped << " |\n"
      << "| clips failed | " << t.failed << " |\n"
      << "| outcomes (tracked, dropped or failed) read from the track cache | " << t.from_cache << " of "
      << t.tracked + t.dropped + t.failed << " |\n"
      << "| frames interpolated / still lost after gap filling | " << t.frames_interpolated << " / " << t.frames_lost
      << " |\n"
      << "| motion: clips / frames used for the PCA / frames held at a neighbour's value | " << c.motion.clips << " / "
      << c.motion.frames_used << " / " << c.motion.frames_held << " |\n"
      << "| alphas.txt: clips / frames | " << c.alpha_clips << " / " << c.alpha_rows << " |\n"
      << "| hmm: training / dev clips (every 10th held out) | " << c.hmm.train_clips << " / " << c.hmm.dev_clips
      << " |\n"
      << "| clips with a word missing from the dictionary (not used) | " << c.hmm.unknown_word_clips << " |\n";
  std::vector<std::string> dropped, failed;
  for (const auto& p : t.dropped_clips) dropped.push_back("`" + p.id + "`: " + p.reason);
  for (const auto& p : t.failed_clips) failed.push_back("`" + p.id + "`: " + p.reason);
  problems(out, "Dropped clips", dropped);
  problems(out, "Failed clips", failed);
  problems(out, "Corpus errors", t.corpus_errors);
}

void motion_section(std::ostream& out, const ReportContent& c) {
  const Eigen::Index n = c.variances.size();
  out << "\n## Motion model\n\n" << n << " modes of the uncentred PCA of landmark displacements from each clip's rest "
      << "shape (units: inter-ocular distance); total displacement variance " << general(c.total_variance)
      << ".\n\n| mode | variance | % of total | cumulative % |\n|---:|---:|---:|---:|\n";
  double cumulative = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double share = c.total_variance > 0 ? 100.0 * c.variances[k] / c.total_variance : 0.0;
    cumulative += share;
    out << "| " << k + 1 << " | " << general(c.variances[k]) << " | " << fixed(share, 2) << " | "
        << fixed(cumulative, 2) << " |\n";
  }
  figure(out, c.variance);
  figure(out, c.modes);
}

void hmm_section(std::ostream& out, const ReportContent& c) {
  const HmmLog& h = c.hmm;
  out << "\n## HMMs\n";
  figure(out, c.likelihood);
  out << "\n| pass | log-likelihood per frame | utterances | skipped |\n|---|---:|---:|---:|\n";
  for (const auto& p : h.passes)
    out << "| " << cell(p.step) << " | " << fixed(p.log_likelihood_per_frame, 4) << " | " << p.utterances << " | "
        << p.skipped << " |\n";
  if (h.realigned_with_sil > 0)  // only the embedded fallback realigns; segmented training takes the aligner's SIL
    out << "\nForced alignment chose an inter-word SIL in " << h.realigned_with_sil << " of " << h.train_clips
        << " training utterances.\n";
  out << "\n| set | dev log-likelihood per frame |\n|---|---:|\n"
      << "| monophone (`hmm_monophone.txt`) | " << fixed(h.dev_monophone_ll, 4) << " |\n"
      << "| tied-state (`hmm_tied.txt`) | " << fixed(h.dev_tied_ll, 4) << " |\n"
      << "| tied minus monophone | " << fixed(h.dev_tied_ll - h.dev_monophone_ll, 4) << " |\n";

  int leaves = 0;
  for (const auto& t : c.trees)
    for (int l : t.leaves) leaves += l;
  size_t tree_count = 0;
  for (const auto& t : c.trees) tree_count += t.leaves.size();
  out << "\n### Tied states\n\n"
      << "- monophone set: " << c.monophones << " HMMs, " << c.monophone_states << " states\n"
      << "- triphones: " << h.triphones_seen << " seen in training, " << c.tied_triphones << " HMMs in the tied set\n"
      << "- " << tree_count << " trees (one per centre phone and state position) with " << leaves << " leaves\n"
      << "- states: " << h.states_before_tying << " before tying, **" << c.tied_pool_states
      << " tied states** in `hmm_tied.txt` (the tree leaves plus the states of SIL and of the monophones)\n";
  if (h.tied_states != c.tied_pool_states)
    out << "- note: the hmm log says " << h.tied_states << " states after tying; the file holds "
        << c.tied_pool_states << " (was the model rewritten after the log?)\n";
  out << "\n| centre | triphones | leaves per state | root questions | split gain (log-likelihood) |\n"
      << "|---|---:|---:|---|---:|\n";
  for (const auto& t : c.trees) {
    std::string leaves_text, questions;
    for (size_t i = 0; i < t.leaves.size(); ++i) {
      leaves_text += (i ? " + " : "") + std::to_string(t.leaves[i]);
      questions += (i ? ", " : "") + t.root_questions[i];
    }
    out << "| " << t.centre << " | " << t.triphones << " | " << leaves_text << " | " << cell(questions) << " | "
        << (t.has_gain ? fixed(t.gain, 1) : "-") << " |\n";
  }
}

void clip_section(std::ostream& out, const ReportContent& c) {
  out << "\n## One clip: `" << c.clip_id << "` (" << c.clip_role << ")\n\n\"" << c.clip_words << "\"\n";
  figure(out, c.alpha);
  if (c.clip.phones.empty()) {
    out << "\nNo phone segmentation: " << c.clip.note << ".\n";
    return;
  }
  if (c.clip.acoustic)
    out << "\nPhones from the speech aligner on the clip's audio (the segments the HMMs were trained on), with "
           "their video frames [first, end):\n\n```\n";
  else
    out << "\nBest path log-likelihood per frame under the monophones: " << fixed(c.clip.log_likelihood, 4)
        << ". Phones with their frames [first, end):\n\n```\n";
  int on_line = 0;
  for (const auto& p : c.clip.phones) {
    // Acoustic phones start on 10 ms steps: fractions of a video frame.
    const int digits = c.clip.acoustic ? 1 : 0;
    out << (on_line % 8 ? "  " : "") << p.label << " [" << fixed(p.first, digits) << "," << fixed(p.end, digits) << ")";
    if (++on_line % 8 == 0) out << '\n';
  }
  if (on_line % 8) out << '\n';
  out << "```\n";
}

void time_section(std::ostream& out, const ReportContent& c) {
  out << "\n## Time and memory\n\n";
  if (c.times.empty()) {
    out << "No timings: `WORK/stage_times.txt` is absent (the stages ran before it was recorded).\n";
    return;
  }
  out << "| stage | wall seconds | peak resident memory so far (MB) | measured |\n|---|---:|---:|---|\n";
  double seconds = 0.0, peak = 0.0;
  for (const auto& t : c.times) {
    const char* when = t.status == "ran"          ? "this run"
                       : t.status == "up-to-date" ? "this run (outputs up to date, skipped)"
                                                  : "an earlier run";
    out << "| " << t.stage << " | " << fixed(t.seconds, 2) << " | " << fixed(t.peak_mb, 1) << " | " << when << " |\n";
    seconds += t.seconds;
    peak = std::max(peak, t.peak_mb);
  }
  out << "| all (sum; peak: the largest) | " << fixed(seconds, 2) << " | " << fixed(peak, 1) << " | |\n\n"
      << "Wall time by `std::chrono::steady_clock` around each stage; memory is the process's peak resident set "
         "(`getrusage` `ru_maxrss`) when the stage ended, a running maximum. The report stage's own time appears "
         "in the next report.\n";
}

}  // namespace

std::vector<TreeRow> summarise_trees(const hmm::ModelSet& tied, const std::vector<hmm::TreeSummary>& logged) {
  std::map<std::string, TreeRow> rows;
  std::map<std::string, std::vector<const hmm::StateTree*>> by_centre;
  for (const auto& t : tied.trees) by_centre[t.centre].push_back(&t);
  for (auto& [centre, trees] : by_centre) {
    std::sort(trees.begin(), trees.end(), [](auto* a, auto* b) { return a->position < b->position; });
    TreeRow& row = rows[centre];
    row.centre = centre;
    for (const auto* t : trees) {
      row.leaves.push_back(int(std::count_if(t->nodes.begin(), t->nodes.end(), [](const hmm::TreeNode& n) { return n.question < 0; })));
      const int q = t->nodes.empty() ? -1 : t->nodes.front().question;
      row.root_questions.push_back(q >= 0 && size_t(q) < tied.questions.size() ? tied.questions[size_t(q)].name : "-");
      for (const auto& s : logged)
        if (s.centre == centre && s.position == t->position) row.gain += s.gain, row.has_gain = true;
    }
  }
  for (const auto& [name, model] : tied.hmms) {
    if (name.find_first_of("-+") == std::string::npos) continue;
    const auto it = rows.find(hmm::parse_triphone(name).centre);
    if (it != rows.end()) ++it->second.triphones;
  }
  std::vector<TreeRow> out;
  for (auto& [centre, row] : rows) out.push_back(std::move(row));
  return out;
}

std::string format_report(const ReportContent& c) {
  std::ostringstream out;
  out << "# Training report: " << c.model_name << "\n\n"
      << "Written by the `report` stage of `likeness train` from the model folder `" << c.model_dir
      << "` and the work folder `" << c.work_dir << "` (landmarks.txt, motion_basis.txt, hmm_monophone.txt, "
      << "hmm_tied.txt; WORK/alphas.txt, track_summary.txt, motion_summary.txt, hmm_log.txt, stage_times.txt). "
      << "The pictures are in `report/`.\n";
  data_section(out, c);
  motion_section(out, c);
  hmm_section(out, c);
  clip_section(out, c);
  time_section(out, c);
  return out.str();
}

}  // namespace likeness::train
