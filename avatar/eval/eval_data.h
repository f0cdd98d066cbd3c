#pragma once
// The clips of an evaluation folder and which of them to evaluate.
//
// The folder has the GRID layout (video/<id>.mp4, align/<id>.align: capture/grid_corpus.h) but
// need not be GRID: any id works, and the transcript is the align file's words with silences
// dropped, so clips the models never saw (held-out sentences, another recording) evaluate the
// same way. A clip whose video or align file is missing, or whose align file does not parse,
// is skipped with its reason; only a folder that cannot be listed at all throws.
#include <filesystem>
#include <string>
#include <vector>

#include "avatar/capture/grid_corpus.h"

namespace likeness::eval {

struct EvalClip {
  std::string id;
  std::filesystem::path video, align;
  std::vector<capture::AlignedWord> words;
  // Whether `likeness train` would read this clip (capture::read_corpus: a GRID id whose
  // sentence matches its words): the dev split counts only these, as training did.
  bool grid_sentence = false;

  std::string transcript() const;  // the spoken words joined by single spaces
};

struct SkippedClip {
  std::string id;
  std::string reason;
};

struct EvalFolder {
  std::vector<EvalClip> clips;       // sorted by id
  std::vector<SkippedClip> skipped;  // unpaired or unreadable files, with the reason
};

// Throws likeness::Error when data_dir, data_dir/video or data_dir/align cannot be listed.
EvalFolder list_eval_folder(const std::filesystem::path& data_dir);

// An id list file: one id per line; blank lines and '#' comments ignored; a line
// "dev_clip <id>" (the hmm stage's log, WORK/hmm_log.txt) counts as <id> and every other line
// of that log is ignored. Throws likeness::Error naming the file and line for a line that is
// not an id (letters, digits, '_' and '-').
std::vector<std::string> load_id_list(const std::filesystem::path& path);

}  // namespace likeness::eval
