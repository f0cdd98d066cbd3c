#include "avatar/motion/basis_file.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/text_line_reader.h"

namespace likeness::motion {
namespace {

constexpr uint32_t kMaxModes = 16, kMaxBlendShapes = 4;  // the engine's compute-pass limits

// The project's numeric line reader plus the basis file's counted header lines.
class LineReader : public TextLineReader {
 public:
  using TextLineReader::TextLineReader;
  uint32_t keyed_count(const char* key, uint32_t limit) {
    std::istringstream line(next(key));
    std::string word;
    long long value = -1;
    if (!(line >> word >> value) || word != key) fail(std::string("expected '") + key + " <count>'");
    if (value < 0 || value > limit) fail(std::string(key) + " " + std::to_string(value) + " is out of range");
    line_ends(line, std::string("'") + key + " " + std::to_string(value) + "'");
    return static_cast<uint32_t>(value);
  }
};

}  // namespace

Basis parse_basis(const std::string& text, const std::string& source) {
  LineReader reader(text, source);
  {
    std::istringstream header(reader.next("the header"));
    std::string magic;
    int version = 0;
    if (!(header >> magic) || magic != "likeness-basis") reader.fail("not a likeness basis file (bad magic)");
    if (!(header >> version) || version != 1)
      reader.fail("unsupported basis version " + std::to_string(version) + " (this build reads version 1)");
    reader.line_ends(header, "the header");
  }
  Basis basis;
  basis.vertex_count = reader.keyed_count("vertices", 10'000'000);
  basis.mode_count = reader.keyed_count("modes", kMaxModes);
  basis.blend_shape_count = reader.keyed_count("blendshapes", kMaxBlendShapes);
  if (basis.vertex_count == 0) reader.fail("a basis needs at least one vertex");
  basis.fields_xyz.reserve(size_t(basis.field_count()) * basis.vertex_count * 3);
  for (uint32_t f = 0; f < basis.field_count(); ++f) {
    std::istringstream field(reader.next("a 'field NAME' line"));
    std::string word, name;
    if (!(field >> word >> name) || word != "field") reader.fail("expected 'field NAME'");
    reader.line_ends(field, "'field " + name + "'");
    basis.names.push_back(name);
    for (uint32_t v = 0; v < basis.vertex_count; ++v) {
      const std::string line = reader.next("a displacement 'dx dy dz'");
      const char* p = line.data();
      const char* end = line.data() + line.size();
      for (int c = 0; c < 3; ++c) {
        while (p < end && (*p == ' ' || *p == '\t')) ++p;
        float value = 0.0f;
        const auto [next, ec] = std::from_chars(p, end, value);
        if (ec != std::errc() || !std::isfinite(value))
          reader.fail("field '" + name + "' vertex " + std::to_string(v) + ": expected three finite numbers");
        basis.fields_xyz.push_back(value);
        p = next;
      }
      while (p < end && (*p == ' ' || *p == '\t')) ++p;
      if (p != end)
        reader.fail("field '" + name + "' vertex " + std::to_string(v) + ": unexpected '" + std::string(p, std::min(end, p + 40)) +
                    "' after the three numbers");
    }
  }
  reader.expect_end("the last field");
  return basis;
}

Basis load_basis(const std::filesystem::path& path) { return parse_basis(read_file(path), path.string()); }

std::string format_basis(const Basis& basis) {
  std::ostringstream out;
  out << "likeness-basis 1\nvertices " << basis.vertex_count << "\nmodes " << basis.mode_count
      << "\nblendshapes " << basis.blend_shape_count << "\n";
  out.precision(9);
  for (uint32_t f = 0; f < basis.field_count(); ++f) {
    out << "field " << (f < basis.names.size() ? basis.names[f] : "field" + std::to_string(f)) << "\n";
    const float* d = &basis.fields_xyz[size_t(f) * basis.vertex_count * 3];
    for (uint32_t v = 0; v < basis.vertex_count; ++v)
      out << d[3 * v] << ' ' << d[3 * v + 1] << ' ' << d[3 * v + 2] << '\n';
  }
  return out.str();
}

void save_basis(const Basis& basis, const std::filesystem::path& path) {
  const std::string text = format_basis(basis);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace likeness::motion
