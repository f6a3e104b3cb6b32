// Errors shared by every layer. InputError is bad user input (a scene file, an image, a
// command-line value): its message names the file, key and value, and the program exits with
// code 2. KITTWIN_DEMAND aborts on a broken internal invariant (a bug, not bad input).
#pragma once

#include <stdexcept>
#include <string>

namespace kittwin {

/// Bad input from the user: a file, key or value that cannot be used. Exit code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

/// A runtime failure that is not the user's input (a device, a socket, a render context).
class RuntimeFailure : public std::runtime_error {
 public:
  explicit RuntimeFailure(const std::string& message) : std::runtime_error(message) {}
};

namespace internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& message);
}  // namespace internal

}  // namespace kittwin

/// Aborts with a message when an internal invariant is broken.
#define KITTWIN_DEMAND(condition)                                                  \
  do {                                                                            \
    if (!(condition)) ::kittwin::internal::DemandFailed(#condition, __FILE__, __LINE__, ""); \
  } while (0)

#define KITTWIN_DEMAND_MSG(condition, message)                                         \
  do {                                                                                \
    if (!(condition))                                                                 \
      ::kittwin::internal::DemandFailed(#condition, __FILE__, __LINE__, (message));   \
  } while (0)
