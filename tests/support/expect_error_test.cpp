// The error-expectation helper itself: it must pass only for a likeness::Error holding every part,
// fail (at the caller's line) for no error, a message lacking a part and another exception type,
// and ASSERT_ must end the test. Failures are caught with gtest-spi, so this suite stays green.
#include "tests/support/expect_error.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace likeness::test {
namespace {

void throw_error(const std::string& message) { throw Error(message); }
void return_normally() {}

TEST(ExpectError, PassesForAnErrorHoldingEveryPart) {
  EXPECT_ERROR_CONTAINS(throw_error("cal.json:3: fx must be positive"), "cal.json:3", "fx must be positive");
  EXPECT_ERROR_CONTAINS(throw_error("anything"));  // no parts: only the type is checked
  const std::string part = "line 3";
  EXPECT_ERROR_CONTAINS(throw_error("face.mesh: line 3: truncated"), part + ":", std::string_view("truncated"));
  ASSERT_ERROR_CONTAINS(throw_error("a, b"), "a, b");
}

TEST(ExpectError, FailsWhenNothingIsThrown) {
  EXPECT_NONFATAL_FAILURE(EXPECT_ERROR_CONTAINS(return_normally(), "cause"),
                          "`return_normally()` returned normally instead of throwing a likeness::Error; "
                          "expected one containing \"cause\"");
}

TEST(ExpectError, FailsWhenTheMessageLacksAPartAndShowsTheMessage) {
  EXPECT_NONFATAL_FAILURE(EXPECT_ERROR_CONTAINS(throw_error("face.mesh: truncated"), "face.mesh", "line 7"),
                          "lacks \"line 7\"\n  message: face.mesh: truncated");
  // Every part is required, not just one of them (the first one is the missing one here).
  EXPECT_NONFATAL_FAILURE(EXPECT_ERROR_CONTAINS(throw_error("face.mesh: truncated"), "line 7", "truncated"),
                          "lacks \"line 7\"\n");
  // Case matters: the parts are substrings, as the find() checks they replace.
  EXPECT_NONFATAL_FAILURE(EXPECT_ERROR_CONTAINS(throw_error("Truncated"), "truncated"), "lacks \"truncated\"");
}

TEST(ExpectError, FailsForAnotherExceptionTypeNamingIt) {
  EXPECT_NONFATAL_FAILURE(EXPECT_ERROR_CONTAINS(throw std::out_of_range("index 9"), "index 9"),
                          "threw std::out_of_range (\"index 9\") instead of a likeness::Error");
  EXPECT_NONFATAL_FAILURE(EXPECT_ERROR_CONTAINS(throw 42), "threw int instead of a likeness::Error");
  EXPECT_NONFATAL_FAILURE(error_message([] { throw std::runtime_error("boom"); }),
                          "threw std::runtime_error (\"boom\")");
}

bool reached_after_assert = false;

void assert_on(void (*f)()) {
  reached_after_assert = false;
  ASSERT_ERROR_CONTAINS(f(), "cause");
  reached_after_assert = true;
}

TEST(ExpectError, AssertIsFatalAndEndsTheFunction) {
  EXPECT_FATAL_FAILURE(assert_on(return_normally), "returned normally");
  EXPECT_FALSE(reached_after_assert);
  EXPECT_FATAL_FAILURE(assert_on([] { throw_error("no such thing"); }), "lacks \"cause\"");
  EXPECT_FALSE(reached_after_assert);
  assert_on([] { throw_error("the cause"); });  // negative control: passes and carries on
  EXPECT_TRUE(reached_after_assert);
}

TEST(ExpectError, ErrorMessageReturnsTheMessageOrEmptyAfterAFailureNamingTheCase) {
  EXPECT_EQ(error_message([] { throw_error("cal.json: not for this surface"); }), "cal.json: not for this surface");
  std::string message = "unchanged";
  EXPECT_NONFATAL_FAILURE(message = error_message(return_normally, "a.wav with 0 channels"),
                          "a.wav with 0 channels: returned normally instead of throwing a likeness::Error");
  EXPECT_EQ(message, "");
}

// The failure must point at the test's line, not at expect_error.h, for both forms.
TEST(ExpectError, FailuresAreReportedAtTheCallersLine) {
  ::testing::TestPartResultArray results;
  int macro_line = 0, function_line = 0;
  {
    const ::testing::ScopedFakeTestPartResultReporter intercept(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
    macro_line = __LINE__ + 1;
    EXPECT_ERROR_CONTAINS(return_normally(), "cause");
    function_line = __LINE__ + 1;
    error_message(return_normally);
  }
  ASSERT_EQ(results.size(), 2);
  EXPECT_STREQ(results.GetTestPartResult(0).file_name(), __FILE__);
  EXPECT_EQ(results.GetTestPartResult(0).line_number(), macro_line);
  EXPECT_STREQ(results.GetTestPartResult(1).file_name(), __FILE__);
  EXPECT_EQ(results.GetTestPartResult(1).line_number(), function_line);
}

TEST(ExpectError, BindsAsOneStatementUnderIfElse) {
  bool else_taken = false;
  if (else_taken)
    EXPECT_ERROR_CONTAINS(return_normally(), "never run");
  else
    else_taken = true;
  EXPECT_TRUE(else_taken);
}

}  // namespace
}  // namespace likeness::test
