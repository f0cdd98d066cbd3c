// Planted corruptions of the committed prototype file: each must fail with an Error that names
// the file, the line and the cause.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/mesh/mesh.h"
#include "tests/support/expect_error.h"

namespace likeness::mesh {
namespace {

namespace fs = std::filesystem;

class CorruptMeshFile : public ::testing::Test {
 protected:
  void SetUp() override { good_ = read_file(prototype_mesh_path()); }

  // 1-based number of the line that starts with `prefix` (the first such line).
  int line_of(const std::string& text, const std::string& prefix) const {
    const size_t at = text.find("\n" + prefix);
    EXPECT_NE(at, std::string::npos) << prefix;
    return 2 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  }

  // Replaces the whole line starting with `prefix` by `replacement`.
  std::string replace_line(const std::string& prefix, const std::string& replacement) const {
    std::string text = good_;
    const size_t begin = text.find("\n" + prefix) + 1;
    const size_t end = text.find('\n', begin);
    text.replace(begin, end - begin, replacement);
    return text;
  }

  // Writes `text` as a file and loads it, so the message is checked as a user would see it.
  std::string load_error(const std::string& name, const std::string& text) const {
    const fs::path path = fs::path(LIKENESS_TEST_OUTPUT_DIR) / "corrupt_mesh" / name;
    write_file_atomically(path, [&](std::ostream& out) { out << text; });
    const std::string message = likeness::test::error_message([&] { load_mesh(path); }, name);
    EXPECT_EQ(message.rfind(path.string() + ":", 0), 0u) << "message must start with the file: " << message;
    return message;
  }

  std::string good_;
};

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "message: " << (haystack)

TEST_F(CorruptMeshFile, TheUncorruptedFileLoads) {
  EXPECT_NO_THROW(parse_mesh(good_, "good"));
}

TEST_F(CorruptMeshFile, TruncatedBetweenLines) {
  const size_t cut = good_.rfind('\n', good_.size() / 2) + 1;
  EXPECT_CONTAINS(load_error("truncated_between_lines.mesh", good_.substr(0, cut)), "truncated");
}

TEST_F(CorruptMeshFile, TruncatedMidLine) {
  const size_t line_start = good_.find("\nf ") + 1;
  EXPECT_CONTAINS(load_error("truncated_mid_line.mesh", good_.substr(0, line_start + 4)), "truncated");
}

TEST_F(CorruptMeshFile, IndexOutOfRange) {
  const std::string text = replace_line("f ", "f 468 1 2");
  const std::string message = load_error("index_468.mesh", text);
  EXPECT_CONTAINS(message, ":" + std::to_string(line_of(good_, "f ")) + ": ");
  EXPECT_CONTAINS(message, "index 468 out of range (468 vertices)");
}

TEST_F(CorruptMeshFile, NotANumber) {
  const std::string message = load_error("nan.mesh", replace_line("v ", "v nan -3.406404 5.979507 0.5 0.65"));
  EXPECT_CONTAINS(message, ":" + std::to_string(line_of(good_, "v ")) + ": ");
  EXPECT_CONTAINS(message, "non-finite number 'nan'");
}

TEST_F(CorruptMeshFile, InfinityAndOverflow) {
  EXPECT_CONTAINS(load_error("inf.mesh", replace_line("v ", "v 0 inf 0 0 0")), "non-finite number 'inf'");
  EXPECT_CONTAINS(load_error("overflow.mesh", replace_line("v ", "v 0 1e39 0 0 0")), "non-finite number '1e39'");
  EXPECT_CONTAINS(load_error("underflow.mesh", replace_line("v ", "v 0 1e-60 0 0 0")), "too small for a float");
}

TEST_F(CorruptMeshFile, MalformedNumber) {
  EXPECT_CONTAINS(load_error("malformed.mesh", replace_line("v ", "v 0 1.5cm 0 0 0")), "malformed number '1.5cm'");
}

TEST_F(CorruptMeshFile, BadMagic) {
  const std::string message = load_error("bad_magic.mesh", replace_line("likeness-mesh", "likeness-mash 1"));
  EXPECT_CONTAINS(message, "bad magic 'likeness-mash'");
}

TEST_F(CorruptMeshFile, UnsupportedVersion) {
  EXPECT_CONTAINS(load_error("version_2.mesh", replace_line("likeness-mesh", "likeness-mesh 2")),
                  "unsupported version '2'");
}

TEST_F(CorruptMeshFile, TooFewVerticesDeclared) {
  const std::string message = load_error("vertices_467.mesh", replace_line("vertices ", "vertices 467"));
  EXPECT_CONTAINS(message, "counts mismatch");
  EXPECT_CONTAINS(message, "more vertex lines than the header's 467");
}

TEST_F(CorruptMeshFile, TooManyVerticesDeclared) {
  const std::string message = load_error("vertices_469.mesh", replace_line("vertices ", "vertices 469"));
  EXPECT_CONTAINS(message, "counts mismatch: the header says 469 vertices, found 468");
}

TEST_F(CorruptMeshFile, TooManyTrianglesDeclared) {
  const std::string message = load_error("triangles_899.mesh", replace_line("triangles ", "triangles 899"));
  EXPECT_CONTAINS(message, "truncated: the header says 899 triangles, found 898");
}

TEST_F(CorruptMeshFile, WrongFieldCount) {
  EXPECT_CONTAINS(load_error("short_face.mesh", replace_line("f ", "f 1 2")), "expected 'f a b c'");
}

TEST_F(CorruptMeshFile, DegenerateTriangle) {
  EXPECT_CONTAINS(load_error("degenerate.mesh", replace_line("f ", "f 5 6 5")),
                  "degenerate triangle: repeated index 5");
}

TEST_F(CorruptMeshFile, SetIndexOutOfRange) {
  EXPECT_CONTAINS(load_error("set_range.mesh", good_ + "set jaw 3 152 468 10\n"), "set index 468 out of range");
}

TEST_F(CorruptMeshFile, SetCountMismatch) {
  EXPECT_CONTAINS(load_error("set_count.mesh", good_ + "set jaw 3 152 10\n"),
                  "counts mismatch: set 'jaw' declares 3 indices, lists 2");
}

TEST_F(CorruptMeshFile, DuplicateSetName) {
  EXPECT_CONTAINS(load_error("set_twice.mesh", good_ + "set jaw 1 152\nset jaw 1 10\n"), "duplicate set name 'jaw'");
}

TEST_F(CorruptMeshFile, UnknownRecord) {
  EXPECT_CONTAINS(load_error("unknown.mesh", good_ + "vn 0 0 1\n"), "unknown record 'vn'");
}

TEST_F(CorruptMeshFile, EmptyFile) {
  EXPECT_CONTAINS(load_error("empty.mesh", ""), "truncated: empty file");
}

}  // namespace
}  // namespace likeness::mesh
