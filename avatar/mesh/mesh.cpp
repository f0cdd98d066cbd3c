#include "avatar/mesh/mesh.h"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <set>
#include <string_view>
#include <system_error>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"

namespace likeness::mesh {
namespace {

constexpr std::string_view kMagic = "likeness-mesh";
constexpr int kVersion = 1;

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const size_t begin = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > begin) words.push_back(line.substr(begin, i - begin));
  }
  return words;
}

// Reads the text one meaningful line at a time, remembering the line number for messages.
class LineReader {
 public:
  LineReader(const std::string& text, const std::string& source) : text_(text), source_(source) {}

  // Next non-blank, non-comment line split into words; empty at the end of the text.
  std::vector<std::string_view> next() {
    while (pos_ < text_.size()) {
      size_t end = text_.find('\n', pos_);
      if (end == std::string_view::npos) end = text_.size();
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_number_;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // files edited on Windows
      std::vector<std::string_view> words = split_words(line);
      if (words.empty() || words[0][0] == '#') continue;
      return words;
    }
    return {};
  }

  // A bad last line with no newline after it is most likely a file cut short mid-line.
  [[noreturn]] void fail(const std::string& cause) const {
    const bool cut_mid_line = pos_ > text_.size() && !text_.empty() && text_.back() != '\n';
    throw Error(source_ + ":" + std::to_string(line_number_) + ": " + cause +
                (cut_mid_line ? " (truncated: the file ends mid-line)" : ""));
  }

 private:
  std::string_view text_;
  const std::string& source_;
  size_t pos_ = 0;
  int line_number_ = 0;
};

// Built by appending: GCC 12 at -O2 warns falsely (-Wrestrict) on "'" + std::string(s) + "'".
std::string in_quotes(std::string_view s) {
  std::string out;
  out.reserve(s.size() + 2);
  out += '\'';
  out += s;
  out += '\'';
  return out;
}

float parse_float(const LineReader& in, std::string_view word) {
  float value = 0.0f;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec == std::errc::result_out_of_range) {
    // Too large becomes infinity in a float; too small (below the subnormals) would become zero.
    double wide = 0.0;
    std::from_chars(word.data(), word.data() + word.size(), wide);
    if (std::fabs(wide) >= 1.0) in.fail("non-finite number " + in_quotes(word) + " (beyond float range)");
    in.fail("number " + in_quotes(word) + " is too small for a float");
  }
  if (ec != std::errc() || end != word.data() + word.size()) in.fail("malformed number " + in_quotes(word));
  if (!std::isfinite(value)) in.fail("non-finite number " + in_quotes(word));
  return value;
}

// A count or index: a plain unsigned decimal that fits in 32 bits.
uint32_t parse_uint(const LineReader& in, std::string_view word, const char* what) {
  uint32_t value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size()) {
    in.fail(std::string("malformed ") + what + " " + in_quotes(word));
  }
  return value;
}

uint32_t parse_index(const LineReader& in, std::string_view word, size_t vertex_count, const char* what) {
  const uint32_t index = parse_uint(in, word, what);
  if (index >= vertex_count) {
    in.fail(std::string(what) + " " + std::to_string(index) + " out of range (" +
            std::to_string(vertex_count) + " vertices)");
  }
  return index;
}

void expect_words(const LineReader& in, const std::vector<std::string_view>& words, size_t count,
                  const char* form) {
  if (words.size() != count) {
    in.fail("expected '" + std::string(form) + "', found " + std::to_string(words.size()) + " words");
  }
}

void parse_header(LineReader& in, Mesh& mesh, uint32_t& vertex_count, uint32_t& triangle_count) {
  auto words = in.next();
  if (words.empty()) in.fail("truncated: empty file, expected 'likeness-mesh 1'");
  if (words[0] != kMagic) in.fail("bad magic " + in_quotes(words[0]) + ", expected 'likeness-mesh 1'");
  if (words.size() != 2 || words[1] != std::to_string(kVersion)) {
    in.fail("unsupported version " + in_quotes(words.size() > 1 ? words[1] : "") +
            " (this build reads version " + std::to_string(kVersion) + ")");
  }

  words = in.next();
  if (words.empty()) in.fail("truncated: expected 'units <word>'");
  if (words[0] != "units") in.fail("expected 'units <word>', found " + in_quotes(words[0]));
  expect_words(in, words, 2, "units <word>");
  mesh.units = std::string(words[1]);

  words = in.next();
  if (words.empty()) in.fail("truncated: expected 'vertices N'");
  if (words[0] != "vertices") in.fail("expected 'vertices N', found " + in_quotes(words[0]));
  expect_words(in, words, 2, "vertices N");
  vertex_count = parse_uint(in, words[1], "vertex count");

  words = in.next();
  if (words.empty()) in.fail("truncated: expected 'triangles M'");
  if (words[0] != "triangles") in.fail("expected 'triangles M', found " + in_quotes(words[0]));
  expect_words(in, words, 2, "triangles M");
  triangle_count = parse_uint(in, words[1], "triangle count");
}

// More records of the kind before than its header count, e.g. a 'v' line where triangles begin.
[[noreturn]] void fail_too_many(const LineReader& in, std::string_view tag, uint32_t vertex_count,
                                uint32_t triangle_count) {
  if (tag == "v") in.fail("counts mismatch: more vertex lines than the header's " + std::to_string(vertex_count));
  in.fail("counts mismatch: more triangle lines than the header's " + std::to_string(triangle_count));
}

// Reads `count` records tagged `tag`; a line with another tag means a header count is wrong.
template <typename ReadRecord>
void parse_records(LineReader& in, std::string_view tag, uint32_t count, const char* what,
                   std::string_view previous_tag, uint32_t previous_count, ReadRecord read_record) {
  for (uint32_t i = 0; i < count; ++i) {
    const auto words = in.next();
    if (words.empty()) {
      in.fail("truncated: the header says " + std::to_string(count) + " " + what + ", found " +
              std::to_string(i));
    }
    if (words[0] == previous_tag) fail_too_many(in, previous_tag, previous_count, 0);
    if (words[0] != tag) {
      in.fail("counts mismatch: the header says " + std::to_string(count) + " " + what +
              ", found " + std::to_string(i) + " before " + in_quotes(words[0]));
    }
    read_record(words);
  }
}

void parse_set(const LineReader& in, const std::vector<std::string_view>& words, Mesh& mesh) {
  if (words.size() < 3) in.fail("expected 'set NAME K i0 ... iK-1'");
  const std::string name(words[1]);
  const uint32_t declared = parse_uint(in, words[2], "set size");
  const size_t listed = words.size() - 3;
  if (declared != listed) {
    in.fail("counts mismatch: set " + in_quotes(name) + " declares " + std::to_string(declared) +
            " indices, lists " + std::to_string(listed));
  }
  if (mesh.vertex_sets.count(name) != 0) in.fail("duplicate set name " + in_quotes(name));
  std::vector<uint32_t> indices;
  indices.reserve(listed);
  std::set<uint32_t> seen;
  for (size_t k = 3; k < words.size(); ++k) {
    const uint32_t index = parse_index(in, words[k], mesh.positions.size(), "set index");
    if (!seen.insert(index).second) {
      in.fail("set " + in_quotes(name) + " lists vertex " + std::to_string(index) + " twice");
    }
    indices.push_back(index);
  }
  mesh.vertex_sets.emplace(name, std::move(indices));
}

bool is_one_word(const std::string& s) {
  return !s.empty() && s.find_first_of(" \t\r\n") == std::string::npos && s[0] != '#';
}

std::string format_float(float value) {
  // Shortest text that reads back to the same float: save then load is lossless.
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, ec == std::errc() ? end : buffer);
}

}  // namespace

Mesh parse_mesh(const std::string& text, const std::string& source_name) {
  LineReader in(text, source_name);
  Mesh mesh;
  uint32_t vertex_count = 0;
  uint32_t triangle_count = 0;
  parse_header(in, mesh, vertex_count, triangle_count);

  mesh.positions.reserve(vertex_count);
  mesh.uvs.reserve(vertex_count);
  parse_records(in, "v", vertex_count, "vertices", "", 0, [&](const std::vector<std::string_view>& w) {
    expect_words(in, w, 6, "v x y z u v");
    mesh.positions.emplace_back(parse_float(in, w[1]), parse_float(in, w[2]), parse_float(in, w[3]));
    mesh.uvs.emplace_back(parse_float(in, w[4]), parse_float(in, w[5]));
  });

  mesh.triangles.reserve(triangle_count);
  parse_records(in, "f", triangle_count, "triangles", "v", vertex_count, [&](const std::vector<std::string_view>& w) {
    expect_words(in, w, 4, "f a b c");
    std::array<uint32_t, 3> t{};
    for (size_t k = 0; k < 3; ++k) t[k] = parse_index(in, w[k + 1], vertex_count, "index");
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) {
      const uint32_t repeated = t[0] == t[1] || t[0] == t[2] ? t[0] : t[1];
      in.fail("degenerate triangle: repeated index " + std::to_string(repeated));
    }
    mesh.triangles.push_back(t);
  });

  for (auto words = in.next(); !words.empty(); words = in.next()) {
    if (words[0] == "set") {
      parse_set(in, words, mesh);
    } else if (words[0] == "v" || words[0] == "f") {
      fail_too_many(in, words[0], vertex_count, triangle_count);
    } else {
      in.fail("unknown record " + in_quotes(words[0]));
    }
  }
  return mesh;
}

void validate_mesh(const Mesh& mesh, const std::string& source_name) {
  const auto fail = [&](const std::string& cause) { throw Error(source_name + ": " + cause); };
  if (!is_one_word(mesh.units)) fail("units " + in_quotes(mesh.units) + " is not one word");
  const size_t n = mesh.positions.size();
  if (mesh.uvs.size() != n) {
    fail("counts mismatch: " + std::to_string(n) + " positions but " + std::to_string(mesh.uvs.size()) + " uvs");
  }
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3& p = mesh.positions[i];
    const glm::vec2& uv = mesh.uvs[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z) || !std::isfinite(uv.x) ||
        !std::isfinite(uv.y)) {
      fail("vertex " + std::to_string(i) + ": non-finite number");
    }
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (uint32_t index : tri) {
      if (index >= n) {
        fail("triangle " + std::to_string(t) + ": index " + std::to_string(index) + " out of range (" +
             std::to_string(n) + " vertices)");
      }
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0]) {
      fail("triangle " + std::to_string(t) + ": degenerate triangle: repeated index");
    }
  }
  for (const auto& [name, indices] : mesh.vertex_sets) {
    if (!is_one_word(name)) fail("set name " + in_quotes(name) + " is not one word");
    std::set<uint32_t> seen;
    for (uint32_t index : indices) {
      if (index >= n) {
        fail("set " + in_quotes(name) + ": set index " + std::to_string(index) + " out of range (" +
             std::to_string(n) + " vertices)");
      }
      if (!seen.insert(index).second) fail("set " + in_quotes(name) + " lists vertex " + std::to_string(index) + " twice");
    }
  }
}

std::string format_mesh(const Mesh& mesh) {
  // Appending piece by piece (rather than chains of operator+) keeps the one buffer growing and
  // avoids GCC 12's false -Wrestrict warnings on string concatenation at -O2.
  std::string out;
  out.reserve(64 + mesh.positions.size() * 48 + mesh.triangles.size() * 16);
  const auto line = [&out](std::string_view tag, std::initializer_list<std::string> fields) {
    out += tag;
    for (const std::string& field : fields) {
      out += ' ';
      out += field;
    }
    out += '\n';
  };
  line(kMagic, {std::to_string(kVersion)});
  line("units", {mesh.units});
  line("vertices", {std::to_string(mesh.positions.size())});
  line("triangles", {std::to_string(mesh.triangles.size())});
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3& p = mesh.positions[i];
    const glm::vec2 uv = i < mesh.uvs.size() ? mesh.uvs[i] : glm::vec2(0.0f);
    line("v", {format_float(p.x), format_float(p.y), format_float(p.z), format_float(uv.x), format_float(uv.y)});
  }
  for (const auto& t : mesh.triangles) {
    line("f", {std::to_string(t[0]), std::to_string(t[1]), std::to_string(t[2])});
  }
  for (const auto& [name, indices] : mesh.vertex_sets) {
    out += "set ";
    out += name;
    out += ' ';
    out += std::to_string(indices.size());
    for (uint32_t index : indices) {
      out += ' ';
      out += std::to_string(index);
    }
    out += '\n';
  }
  return out;
}

Mesh load_mesh(const std::filesystem::path& path) {
  return parse_mesh(read_file(path), path.string());
}

void save_mesh(const Mesh& mesh, const std::filesystem::path& path) {
  // Refuse to write what load_mesh would reject: a file that cannot be read back is worse than none.
  validate_mesh(mesh, path.string());
  const std::string text = format_mesh(mesh);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

std::filesystem::path prototype_mesh_path() {
  // An installed build has no source tree; LIKENESS_DATA_DIR names the folder the mesh was
  // installed to. The build-time source path serves development builds and tests.
  if (const char* dir = std::getenv("LIKENESS_DATA_DIR"); dir != nullptr && dir[0] != '\0') {
    return std::filesystem::path(dir) / "canonical_face.mesh";
  }
  return std::filesystem::path(LIKENESS_SOURCE_DIR "/avatar/prototype/canonical_face.mesh");
}

}  // namespace likeness::mesh
