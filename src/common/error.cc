#include "common/error.h"

#include <cstdio>
#include <cstdlib>

namespace kittwin::internal {

void DemandFailed(const char* condition, const char* file, int line, const std::string& message) {
  std::fprintf(stderr, "kittwin: internal error: %s:%d: DEMAND(%s) failed%s%s\n", file, line,
               condition, message.empty() ? "" : ": ", message.c_str());
  std::abort();
}

}  // namespace kittwin::internal
