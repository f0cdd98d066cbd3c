#pragma once
// "This call must fail with a likeness::Error naming its cause": the one check every loader,
// parser and validator test makes for bad input. Failures are reported at the test's own line
// (the macros' __FILE__/__LINE__, error_message's std::source_location), not in this header, and
// show the statement, the actual message, and for another exception type what was thrown.
//
//   EXPECT_ERROR_CONTAINS(load_mesh(path), path.string() + ":", "line 7", "truncated");
//   ASSERT_ERROR_CONTAINS(parse(text), "expected 6");        // stops the test when it fails
//   const std::string m = likeness::test::error_message([&] { load_mesh(path); }, "truncated file");
//   EXPECT_EQ(m.rfind(path.string() + ":", 0), 0u) << m;      // extra checks on the message
//
// Spell error_message in full: inside likeness::calib or likeness::capture, `test::` names those
// modules' own test namespaces. ASSERT_ERROR_CONTAINS, like FAIL(), needs a void function. A
// statement with a top-level comma outside parentheses (a braced list) goes in a helper or lambda.
#include <gtest/gtest.h>

#include <cxxabi.h>

#include <cstdlib>
#include <exception>
#include <initializer_list>
#include <memory>
#include <source_location>
#include <string>
#include <string_view>
#include <typeinfo>
#include <utility>
#include <vector>

#include "avatar/common/error.h"

namespace likeness::test {
namespace expect_error_detail {

// A readable type name ("std::out_of_range", not "St12out_of_range"), so a failure says what was
// thrown instead of likeness::Error.
inline std::string readable_type_name(const std::type_info& type) {
  int status = 0;
  const std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status),
                                                    std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

// Only called from inside a catch handler: names the exception being handled.
inline std::string describe_current_exception() {
  try {
    throw;
  } catch (const std::exception& e) {
    return readable_type_name(typeid(e)) + " (\"" + e.what() + "\")";
  } catch (...) {
    const std::type_info* type = abi::__cxa_current_exception_type();
    return type ? readable_type_name(*type) : std::string("an exception of unknown type");
  }
}

// What running the code under test gave: the Error's message, or why there is none.
struct Outcome {
  bool threw_error = false;
  std::string text;  // the likeness::Error's what() if threw_error, else a description of the failure
};

template <class F>
Outcome run_expecting_error(F&& f) {
  try {
    std::forward<F>(f)();
  } catch (const Error& e) {
    return {true, e.what()};
  } catch (...) {
    return {false, "threw " + describe_current_exception() + " instead of a likeness::Error"};
  }
  return {false, "returned normally instead of throwing a likeness::Error"};
}

template <class Parts>
std::string quoted_list(const Parts& parts) {
  std::string out;
  for (const std::string_view part : parts) out += (out.empty() ? "\"" : ", \"") + std::string(part) + "\"";
  return out;
}

// The whole check behind EXPECT_/ASSERT_ERROR_CONTAINS; `statement` is its source text.
template <class F>
::testing::AssertionResult error_contains(F&& f, std::string_view statement,
                                          std::initializer_list<std::string_view> parts) {
  const Outcome outcome = run_expecting_error(std::forward<F>(f));
  if (!outcome.threw_error) {
    auto failure = ::testing::AssertionFailure() << "`" << statement << "` " << outcome.text;
    if (parts.size() > 0) failure << "; expected one containing " << quoted_list(parts);
    return failure;
  }
  std::vector<std::string_view> missing;
  for (const std::string_view part : parts)
    if (outcome.text.find(part) == std::string::npos) missing.push_back(part);
  if (!missing.empty())
    return ::testing::AssertionFailure() << "the likeness::Error from `" << statement << "` lacks "
                                         << quoted_list(missing) << "\n  message: " << outcome.text;
  return ::testing::AssertionSuccess();
}

}  // namespace expect_error_detail

// Runs f and returns the likeness::Error message it throws, for checks beyond "contains". When f
// returns normally or throws another type, records a non-fatal failure at the caller's line
// naming `what` (the case under test) and returns "" (so later find() checks fail too).
template <class F>
std::string error_message(F&& f, std::string_view what = {},
                          const std::source_location where = std::source_location::current()) {
  expect_error_detail::Outcome outcome = expect_error_detail::run_expecting_error(std::forward<F>(f));
  if (outcome.threw_error) return std::move(outcome.text);
  ADD_FAILURE_AT(where.file_name(), static_cast<int>(where.line()))
      << (what.empty() ? std::string() : std::string(what) + ": ") << outcome.text;
  return {};
}

}  // namespace likeness::test

// EXPECT that `statement` throws a likeness::Error whose message contains every one of the
// following arguments (strings). Another exception type, or none, is a failure naming it.
#define EXPECT_ERROR_CONTAINS(statement, ...) LIKENESS_ERROR_CONTAINS_(statement, ADD_FAILURE, __VA_ARGS__)
// The same, ending the test on failure (for code after it that needs the error to have happened).
#define ASSERT_ERROR_CONTAINS(statement, ...) LIKENESS_ERROR_CONTAINS_(statement, FAIL, __VA_ARGS__)

// The if/else reports at the caller's line. The switch is gtest's own guard: without it a caller's
// `if (c) EXPECT_ERROR_CONTAINS(...); else ...` draws GCC's -Wdangling-else.
#define LIKENESS_ERROR_CONTAINS_(statement, report, ...)                                                     \
  switch (0)                                                                                                  \
  case 0:                                                                                                     \
  default:                                                                                                    \
    if (const ::testing::AssertionResult likeness_error_check_ =                                              \
            ::likeness::test::expect_error_detail::error_contains([&] { statement; }, #statement, {__VA_ARGS__})) \
      ;                                                                                                       \
    else                                                                                                      \
      report() << likeness_error_check_.message()
