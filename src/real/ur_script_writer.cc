#include "real/ur_script_writer.h"

#include <cstdio>
#include <sstream>

#include "real/motion_guard.h"

namespace kittwin::real {
namespace {

std::string JointList(const robot::JointVector& q) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "[%.6f, %.6f, %.6f, %.6f, %.6f, %.6f]", q[0], q[1], q[2], q[3],
                q[4], q[5]);
  return buf;
}

std::string Num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.6g", v);
  return buf;
}

}  // namespace

std::string TrajectoryToUrScript(const robot::JointTrajectory& trajectory,
                                 const UrScriptOptions& o) {
  std::ostringstream s;
  std::istringstream comment(o.comment);
  for (std::string line; std::getline(comment, line);) s << "# " << line << "\n";
  const double scale = o.time_scale < 1.0 ? 1.0 : o.time_scale;
  s << "# " << trajectory.t_s.size() << " knots, " << Num(trajectory.duration_s())
    << " s as planned";
  if (scale != 1.0) s << ", time scale " << Num(scale);
  s << "\n";
  s << "def " << o.program_name << "():\n";
  if (trajectory.empty()) {
    s << "  # empty trajectory: nothing to do\nend\n";
    return s.str();
  }
  if (o.style == UrScriptOptions::Style::kServoj) {
    const auto setpoints = SampleTrajectory(trajectory, o.period_s, scale);
    s << "  # " << setpoints.size() << " servoj setpoints every " << Num(o.period_s) << " s\n";
    s << "  movej(" << JointList(setpoints.front()) << ", a=0.5, v=0.2)  # already there\n";
    for (size_t i = 1; i < setpoints.size(); ++i) {
      s << "  servoj(" << JointList(setpoints[i]) << ", 0, 0, " << Num(o.period_s) << ", "
        << Num(o.lookahead_time_s) << ", " << Num(o.gain) << ")\n";
    }
    s << "  stopj(" << Num(o.stop_decel_rad_s2) << ")\n";
  } else {
    for (size_t i = 0; i < trajectory.q.size(); ++i) {
      const bool last = i + 1 == trajectory.q.size();
      s << "  movej(" << JointList(trajectory.q[i]) << ", a=" << Num(o.movej_accel_rad_s2)
        << ", v=" << Num(o.movej_speed_rad_s / scale)
        << ", r=" << Num(last ? 0.0 : o.blend_radius_m) << ")\n";
    }
  }
  s << "end\n";
  return s.str();
}

}  // namespace kittwin::real
