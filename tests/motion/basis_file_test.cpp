// The basis file (avatar/motion/basis_file.h): what is written reads back, and a file that holds
// more or less than its header counts is named as damaged, never read as something else.
#include "avatar/motion/basis_file.h"

#include <gtest/gtest.h>

#include "tests/support/expect_error.h"
#include "tests/support/replaced_once.h"

namespace likeness::motion {
namespace {

Basis two_vertex_basis() {
  Basis b;
  b.vertex_count = 2;
  b.mode_count = 1;
  b.blend_shape_count = 1;
  b.names = {"jaw", "blink"};
  b.fields_xyz = {0.5f, -1.25f, 2.0f, 0.0f, 0.125f, -3.0f,   // jaw
                  1.0f, 0.0f, 0.0f, 0.0f, -0.5f, 0.25f};    // blink
  return b;
}

// The formatted text with `old` replaced by `with` (the test fails when `old` is not there).
std::string edited(const std::string& old, const std::string& with) {
  return likeness::test::replaced_once(format_basis(two_vertex_basis()), old, with);
}

TEST(BasisFile, RoundTrips) {
  const Basis b = two_vertex_basis();
  const Basis back = parse_basis(format_basis(b) + "# a comment\n\n", "b.basis");
  EXPECT_EQ(back.vertex_count, 2u);
  EXPECT_EQ(back.mode_count, 1u);
  EXPECT_EQ(back.blend_shape_count, 1u);
  EXPECT_EQ(back.names, b.names);
  EXPECT_EQ(back.fields_xyz, b.fields_xyz);

  // Written on Windows (CRLF), with whitespace-only lines between records: the same basis.
  std::string crlf;
  for (const char c : format_basis(b)) crlf += c == '\n' ? std::string("\r\n  \t\r\n") : std::string(1, c);
  const Basis again = parse_basis(crlf, "crlf.basis");
  EXPECT_EQ(again.names, b.names);
  EXPECT_EQ(again.fields_xyz, b.fields_xyz);
}

TEST(BasisFile, TooLittleIsNamed) {
  const std::string text = format_basis(two_vertex_basis());
  EXPECT_ERROR_CONTAINS(parse_basis(text.substr(0, text.find("field blink")), "b.basis"), "b.basis:",
                        "file ends early");
  EXPECT_ERROR_CONTAINS(parse_basis(edited("0.5 -1.25 2", "0.5 -1.25"), "b.basis"), "b.basis:6:",
                        "vertex 0: expected three finite numbers");
  EXPECT_ERROR_CONTAINS(parse_basis(edited("likeness-basis 1", "likeness-basis 2"), "b.basis"),
                        "unsupported basis version 2");
}

TEST(BasisFile, MoreThanTheHeaderCountsIsNamed) {
  EXPECT_ERROR_CONTAINS(parse_basis(edited("0.5 -1.25 2", "0.5 -1.25 2 7"), "b.basis"), "b.basis:6:",
                        "vertex 0: unexpected '7' after the three numbers");
  EXPECT_ERROR_CONTAINS(parse_basis(edited("vertices 2", "vertices 2 3"), "b.basis"), "b.basis:2:",
                        "unexpected '3' after 'vertices 2'");
  EXPECT_ERROR_CONTAINS(parse_basis(edited("field jaw", "field jaw left"), "b.basis"),
                        "unexpected 'left' after 'field jaw'");
  EXPECT_ERROR_CONTAINS(parse_basis(edited("likeness-basis 1", "likeness-basis 1 beta"), "b.basis"),
                        "unexpected 'beta' after the header");
  // A field more than counted (blendshapes 1 written as 0): the blink field is left over.
  EXPECT_ERROR_CONTAINS(parse_basis(edited("blendshapes 1", "blendshapes 0"), "b.basis"), "b.basis:8:",
                        "unexpected line after the last field");
}

}  // namespace
}  // namespace likeness::motion
