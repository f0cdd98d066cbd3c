// The evaluation folder: pairing, bad files skipped with their reason, id lists.
#include <fstream>

#include <gtest/gtest.h>

#include "avatar/common/error.h"
#include "avatar/eval/eval_data.h"
#include "tests/support/expect_error.h"

namespace likeness::eval {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "eval" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

const char* kGoodAlign = "0 10000 sil\n10000 20000 bin\n20000 30000 blue\n30000 40000 at\n"
                         "40000 50000 f\n50000 60000 two\n60000 70000 now\n70000 75000 sil\n";

TEST(EvalFolder, PairsFilesAndSkipsTheRestWithReasons) {
  const fs::path dir = fresh_dir("folder");
  write(dir / "video/bbaf2n.mp4", "not really a video, but paired");
  write(dir / "align/bbaf2n.align", kGoodAlign);
  write(dir / "video/novideo.txt", "ignored: not .mp4");
  write(dir / "video/alone.mp4", "x");
  write(dir / "align/orphan.align", kGoodAlign);
  write(dir / "video/corrupt.mp4", "x");
  write(dir / "align/corrupt.align", "0 10000 sil\nthis is not a line\n");
  write(dir / "video/silent.mp4", "x");
  write(dir / "align/silent.align", "0 75000 sil\n");
  write(dir / "video/other.mp4", "x");
  write(dir / "align/other.align", "0 10000 sil\n10000 30000 hello\n30000 75000 sil\n");
  const EvalFolder f = list_eval_folder(dir);
  ASSERT_EQ(f.clips.size(), 2u);
  EXPECT_EQ(f.clips[0].id, "bbaf2n");
  EXPECT_TRUE(f.clips[0].grid_sentence);
  EXPECT_EQ(f.clips[0].transcript(), "bin blue at f two now");
  EXPECT_EQ(f.clips[1].id, "other");  // not a GRID id: still evaluated, in no training split
  EXPECT_FALSE(f.clips[1].grid_sentence);
  ASSERT_EQ(f.skipped.size(), 4u);
  EXPECT_EQ(f.skipped[0].id, "alone");
  EXPECT_NE(f.skipped[0].reason.find("no align file"), std::string::npos);
  EXPECT_EQ(f.skipped[1].id, "corrupt");
  EXPECT_NE(f.skipped[1].reason.find("corrupt.align:2"), std::string::npos) << f.skipped[1].reason;
  EXPECT_EQ(f.skipped[2].id, "orphan");
  EXPECT_NE(f.skipped[2].reason.find("no video"), std::string::npos);
  EXPECT_EQ(f.skipped[3].id, "silent");
  EXPECT_NE(f.skipped[3].reason.find("no spoken word"), std::string::npos);
}

TEST(EvalFolder, AFolderWithoutTheLayoutIsAnError) {
  const fs::path dir = fresh_dir("no_layout");
  EXPECT_THROW(list_eval_folder(dir / "missing"), Error);
  EXPECT_THROW(list_eval_folder(dir), Error);  // no video/ nor align/
  fs::create_directories(dir / "video");
  fs::create_directories(dir / "align");
  EXPECT_TRUE(list_eval_folder(dir).clips.empty());  // empty but well formed: the caller decides
}

TEST(EvalFolder, IdListsPlainAndFromTheHmmLog) {
  const fs::path dir = fresh_dir("ids");
  write(dir / "plain.txt", "# dev clips\nbbaf2n\n\n  lgbf8n  # trailing comment\n");
  EXPECT_EQ(load_id_list(dir / "plain.txt"), (std::vector<std::string>{"bbaf2n", "lgbf8n"}));
  write(dir / "hmm_log.txt", "likeness-hmm-log 1\ntrain_clips 801\ndev_clips 2\ndev_clip bbas3a\ndev_clip bbbm2p\n");
  EXPECT_EQ(load_id_list(dir / "hmm_log.txt"), (std::vector<std::string>{"bbas3a", "bbbm2p"}));
  write(dir / "bad.txt", "bbaf2n\nnot an id\n");
  ASSERT_ERROR_CONTAINS(load_id_list(dir / "bad.txt"), "bad.txt:2");
  EXPECT_THROW(load_id_list(dir / "missing.txt"), Error);
}

}  // namespace
}  // namespace likeness::eval
