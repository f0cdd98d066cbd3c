#pragma once
// Expected failures (bad input files, missing devices) are reported as likeness::Error: the
// caller decides, and the CLI prints what() and exits non-zero. Bugs use assert instead.
#include <stdexcept>
#include <string>

namespace likeness {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace likeness
