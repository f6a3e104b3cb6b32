#include "real/ur_control_script.h"

#include <sstream>

namespace kittwin::real {

const char* ToString(UrCommandError e) {
  switch (e) {
    case UrCommandError::kNone:
      return "none";
    case UrCommandError::kStreamStalled:
      return "setpoint stream stalled";
    case UrCommandError::kUnknownCommand:
      return "unknown command";
    case UrCommandError::kAborted:
      return "aborted by a newer command";
    case UrCommandError::kNotSettled:
      return "did not settle at the final setpoint";
  }
  return "unknown error code";
}

std::string StopScript(double decel_rad_s2) {
  std::ostringstream s;
  s << "def kittwin_stop():\n  stopj(" << decel_rad_s2 << ")\nend\n";
  return s.str();
}

}  // namespace kittwin::real
