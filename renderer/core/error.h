// Errors that reach a user. Every message names what is wrong and where.
#pragma once

#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace bdlc {

// A problem with input that the user can fix: a scene file, a config, an
// image. `where` is "file:line" when known.
class InputError : public std::runtime_error {
 public:
  InputError(std::string where, const std::string& what)
      : std::runtime_error(where.empty() ? what : where + ": " + what), where_(std::move(where)) {}
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

// A problem with the command line itself: an unknown or malformed flag, a
// flag's value out of range (exit code 2, where InputError gives 1).
class UsageError : public InputError {
 public:
  using InputError::InputError;
};

template <typename... Args>
[[noreturn]] void ThrowInputError(std::string where, fmt::format_string<Args...> f,
                                  Args&&... args) {
  throw InputError(std::move(where), fmt::format(f, std::forward<Args>(args)...));
}

}  // namespace bdlc
