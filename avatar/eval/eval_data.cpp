#include "avatar/eval/eval_data.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <system_error>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::eval {
namespace {

namespace fs = std::filesystem;

// id -> path of every regular file in `dir` with the extension.
std::map<std::string, fs::path> files_by_id(const fs::path& dir, const std::string& extension) {
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw Error("cannot list '" + dir.string() + "': " + ec.message());
  std::map<std::string, fs::path> out;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) throw Error("cannot list '" + dir.string() + "': " + ec.message());
    if (it->path().extension() == extension) out[it->path().stem().string()] = it->path();
  }
  return out;
}

bool is_id(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

std::string EvalClip::transcript() const {
  std::string text;
  for (const auto& w : capture::spoken_words(words)) text += (text.empty() ? "" : " ") + w;
  return text;
}

EvalFolder list_eval_folder(const fs::path& data_dir) {
  std::error_code ec;
  if (!fs::is_directory(data_dir, ec)) throw Error("data folder '" + data_dir.string() + "' does not exist");
  for (const char* sub : {"video", "align"})
    if (!fs::is_directory(data_dir / sub, ec))
      throw Error("data folder '" + data_dir.string() + "' has no " + sub + "/ folder (expected video/<id>.mp4 and align/<id>.align)");
  const auto videos = files_by_id(data_dir / "video", ".mp4");
  const auto aligns = files_by_id(data_dir / "align", ".align");
  EvalFolder folder;
  for (const auto& [id, video] : videos) {
    const auto a = aligns.find(id);
    if (a == aligns.end()) {
      folder.skipped.push_back({id, "no align file align/" + id + ".align for video/" + id + ".mp4"});
      continue;
    }
    EvalClip clip{id, video, a->second, {}, false};
    try {
      clip.words = capture::load_align(clip.align);
    } catch (const Error& e) {
      folder.skipped.push_back({id, e.what()});
      continue;
    }
    if (capture::spoken_words(clip.words).empty()) {
      folder.skipped.push_back({id, "align file '" + clip.align.string() + "' has no spoken word"});
      continue;
    }
    try {
      capture::check_alignment_matches_id(id, clip.words);
      clip.grid_sentence = true;
    } catch (const Error&) {
      clip.grid_sentence = false;  // not a GRID id, or another sentence: still evaluated
    }
    folder.clips.push_back(std::move(clip));
  }
  for (const auto& [id, align] : aligns)
    if (!videos.contains(id)) folder.skipped.push_back({id, "no video video/" + id + ".mp4 for align/" + id + ".align"});
  std::sort(folder.skipped.begin(), folder.skipped.end(),
            [](const SkippedClip& a, const SkippedClip& b) { return a.id < b.id; });
  return folder;
}

std::vector<std::string> load_id_list(const fs::path& path) {
  std::istringstream in(read_file(path));
  std::vector<std::string> ids;
  std::string line;
  bool hmm_log = false;
  for (int number = 1; std::getline(in, line); ++number) {
    line = trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    if (number == 1 && line.rfind("likeness-hmm-log", 0) == 0) {
      hmm_log = true;
      continue;
    }
    if (line.rfind("dev_clip ", 0) == 0) line = trim(line.substr(9));
    else if (hmm_log) continue;
    if (!is_id(line))
      throw Error(path.string() + ":" + std::to_string(number) + ": '" + line +
                  "' is not a clip id (letters, digits, '_' or '-')");
    ids.push_back(line);
  }
  return ids;
}

}  // namespace likeness::eval
