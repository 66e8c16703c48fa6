#pragma once
// Error types and argument checks shared by every kgrasp library.
//
// File and CLI boundaries throw kg::InputError naming the file, the line or
// dataset, and what was expected. Public functions reject bad arguments with
// kg::ArgumentError naming the argument. Internal invariants are asserts.

#include <sstream>
#include <stdexcept>
#include <string>

namespace kg {

// Bad external input: a file, a dataset in a bundle, a CLI value.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A caller passed an argument outside the function's contract.
class ArgumentError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

namespace internal {
template <typename... Parts>
std::string Concat(const Parts&... parts) {
  std::ostringstream out;
  (out << ... << parts);
  return out.str();
}
}  // namespace internal

// Throws kg::ArgumentError("<function>: <message>") unless `condition` holds.
#define KG_CHECK_ARG(condition, ...)                                                  \
  do {                                                                                \
    if (!(condition)) {                                                               \
      throw ::kg::ArgumentError(::kg::internal::Concat(__func__, ": ", __VA_ARGS__)); \
    }                                                                                 \
  } while (false)

}  // namespace kg
