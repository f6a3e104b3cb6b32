// The bring-up commands against the twin served as a controller (src/serve's peers with the
// simulated cell behind them): hw move --joints/--pose within the caps after a confirmation,
// refused outside the workspace box; hw gripper activate/close; hw camera capture writes a frame
// that the replay camera reads. Bad input exits 2 naming the option.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "common/file_io.h"
#include "real/motion_guard.h"
#include "frame_format/frame_folder.h"
#include "replay/replay_camera.h"
#include "serve/served_twin.h"
#include "../serve/served_cell_file.h"

namespace kittwin::app {
namespace {

namespace fs = std::filesystem;

struct Served {
  scene::Scene scene = scene::LoadScene("tests/real/peers/rehearsal_cell.yaml");
  serve::ServedTwin twin{scene, {}};
  fs::path dir = fs::temp_directory_path() / ("kittwin_cmd_hw_" + std::to_string(::getpid()));
  fs::path cell;
  Served() {
    fs::remove_all(dir);
    fs::create_directories(dir);
    cell = serve::ServedCellFile(twin, dir, /*raised_caps=*/false);
  }
  int Hw(const std::string& args, const std::string& stdin_text = "") {
    const std::string cmd = "printf '" + stdin_text + "' | " KITTWIN_BINARY_DIR "/kittwin hw " +
                            args + " --scene " + cell.string() + " > " + (dir / "out.txt").string() +
                            " 2>&1";
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  }
  std::string Out() { return ReadTextFile(dir / "out.txt"); }
};

std::string List(const robot::JointVector& q) {
  std::ostringstream s;
  s.precision(10);
  for (int j = 0; j < 6; ++j) s << (j ? "," : "") << q[j];
  return s.str();
}

TEST(CmdHwTest, MoveGoesToTheJointsOrThePoseAfterTheConfirmationAndRefusesOutsideTheBox) {
  Served s;
  const robot::JointVector q0 = s.twin.cell().arm().JointPositions();
  robot::JointVector q1 = q0;
  q1[0] += 0.15;
  EXPECT_EQ(s.Hw("move --joints " + List(q1), "no\\n"), 1);
  EXPECT_NE(s.Out().find("NO collision check"), std::string::npos) << s.Out();
  EXPECT_NE(s.Out().find("not confirmed; nothing was sent"), std::string::npos) << s.Out();
  EXPECT_LT((s.twin.cell().arm().JointPositions() - q0).cwiseAbs().maxCoeff(), 1e-6);
  ASSERT_EQ(s.Hw("move --joints " + List(q1), "yes\\n"), 0) << s.Out();
  EXPECT_LT((s.twin.cell().arm().JointPositions() - q1).cwiseAbs().maxCoeff(), 0.01);
  // --pose: the flange 5 cm lower, same orientation (rotation vector as the pendant shows it).
  const Pose X = real::Ur10Flange(s.twin.cell().arm().JointPositions());
  const Eigen::AngleAxisd r(X.linear());
  const Eigen::Vector3d rv = r.angle() * r.axis();
  std::ostringstream pose;
  pose << X.translation().x() << "," << X.translation().y() << "," << X.translation().z() - 0.05
       << "," << rv.x() << "," << rv.y() << "," << rv.z();
  ASSERT_EQ(s.Hw("move --yes --pose " + pose.str()), 0) << s.Out();
  const Pose X2 = real::Ur10Flange(s.twin.cell().arm().JointPositions());
  EXPECT_NEAR(X2.translation().z(), X.translation().z() - 0.05, 0.005);
  // Below the workspace box (z min 0.03 m): the backend refuses, nothing moves.
  robot::JointVector low = s.twin.cell().arm().JointPositions();
  low[1] += 1.2;
  EXPECT_EQ(s.Hw("move --yes --joints " + List(low)), 1);
  EXPECT_NE(s.Out().find("outside the workspace box"), std::string::npos) << s.Out();
  EXPECT_EQ(s.Hw("move --yes --joints 1,2,3"), 2);
  EXPECT_NE(s.Out().find("option --joints"), std::string::npos) << s.Out();
}

TEST(CmdHwTest, GripperActivatesAndClosesAndCameraCaptureWritesARenderFrame) {
  Served s;
  ASSERT_EQ(s.Hw("gripper activate --yes"), 0) << s.Out();
  ASSERT_EQ(s.Hw("gripper close --yes"), 0) << s.Out();
  EXPECT_GT(s.twin.cell().gripper().FingerPosition(0), 150.0);
  EXPECT_EQ(s.Hw("gripper mode 1 --yes"), 0) << s.Out();
  EXPECT_EQ(s.Hw("gripper close", "no\\n"), 1);
  const fs::path frame = s.dir / "frame";
  ASSERT_EQ(s.Hw("camera capture --out " + frame.string()), 0) << s.Out();
  const frame_format::RecordedFrame f = frame_format::ReadFrameFolder(frame);
  EXPECT_EQ(f.frame.K.width, s.scene.camera.K.width);
  ASSERT_TRUE(f.X_WC.has_value());
}

}  // namespace
}  // namespace kittwin::app
