// Minimal levelled logging to stderr. Never used for decisions; the level is process-wide.
#pragma once

#include <sstream>
#include <string>

namespace kittwin {

enum class LogLevel { kDebug = 0, kInfo = 1, kWarn = 2, kError = 3, kOff = 4 };

void SetLogLevel(LogLevel level);
LogLevel GetLogLevel();
void LogMessage(LogLevel level, const std::string& message);

}  // namespace kittwin

#define KITTWIN_LOG(level, expr)                                            \
  do {                                                                      \
    if (::kittwin::LogLevel::level >= ::kittwin::GetLogLevel()) {           \
      std::ostringstream kittwin_log_stream;                                \
      kittwin_log_stream << expr;                                           \
      ::kittwin::LogMessage(::kittwin::LogLevel::level, kittwin_log_stream.str()); \
    }                                                                       \
  } while (0)
