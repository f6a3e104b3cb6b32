#include "common/log.h"

#include <atomic>
#include <cstdio>

namespace kittwin {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::kWarn)};
const char* Name(LogLevel l) {
  switch (l) {
    case LogLevel::kDebug: return "debug";
    case LogLevel::kInfo: return "info";
    case LogLevel::kWarn: return "warning";
    case LogLevel::kError: return "error";
    default: return "";
  }
}
}  // namespace

void SetLogLevel(LogLevel level) { g_level = static_cast<int>(level); }
LogLevel GetLogLevel() { return static_cast<LogLevel>(g_level.load()); }
void LogMessage(LogLevel level, const std::string& message) {
  std::fprintf(stderr, "kittwin %s: %s\n", Name(level), message.c_str());
}

}  // namespace kittwin
