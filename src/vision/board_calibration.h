// Chessboard calibration of an eye-in-hand camera with OpenCV: inner corners of a cols x rows
// board in a colour frame (findChessboardCorners + cornerSubPix, the origin fixed by the board's
// colours), pinhole intrinsics (calibrateCamera, no distortion: the model the task uses), the
// board's pose per view (solvePnP) and the hand-eye mount X_FC (calibrateHandEye, Tsai).
// Metres, radians, pixels; camera frame as OpenCV's. Nothing here throws for a bad view.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/depth_frame.h"
#include "common/pose.h"

namespace kittwin::vision {

/// Board frame P: at the centre of the board's face, x along the cols, y along the rows, z out of
/// the printed face (a board face up on a table: z up).
struct BoardGeometry {
  int cols = 9, rows = 6;    // inner corners
  double square_m = 0.025;
};

/// The inner corners in P (z = 0), row by row: corner (i, j) at ((i - (cols-1)/2) s,
/// (j - (rows-1)/2) s). The square outside corner (0, 0) is black, outside the last one white.
std::vector<Eigen::Vector3d> BoardCornerPoints(const BoardGeometry& board);

/// The corners in `frame`'s colour image in BoardCornerPoints' order, to a tenth of a pixel or
/// better; none when the board is not wholly seen (or the frame has no colour).
std::optional<std::vector<Eigen::Vector2d>> FindBoardCorners(const DepthFrame& frame,
                                                             const BoardGeometry& board);

/// One view of the board: the flange pose as the arm reported it, and the corners found.
struct BoardView {
  Pose X_BF = Pose::Identity();
  std::vector<Eigen::Vector2d> corners_px;
};

struct BoardCalibration {
  bool ok = false;
  std::string message;                 // why not, when !ok
  CameraIntrinsics K;
  std::vector<int> used;               // the views used (a view 3x worse than the median is not)
  double reprojection_rms_px = 0;      // calibrateCamera's RMS over every corner of those views
  std::vector<Pose> X_CP;              // the board in the camera per used view (solvePnP with K)
  Pose X_FC = Pose::Identity();        // the camera in the flange
  Pose X_BP = Pose::Identity();        // the board in the robot base (mean over the views)
  double hand_eye_rms_m = 0;           // RMS distance of X_BF X_FC X_CP (per view) from X_BP
  double hand_eye_rms_rad = 0;         // and RMS angle between their rotations
};

/// Calibrates from >= 3 views (the hand-eye needs two rotations about different axes). `guess`
/// gives the image size and the starting intrinsics. A view whose own reprojection RMS is over
/// 3x the median (and 0.5 px) is left out once and the rest refitted (a misread board).
BoardCalibration CalibrateBoard(const std::vector<BoardView>& views, const BoardGeometry& board,
                                const CameraIntrinsics& guess);

/// Writes `frame`'s colour image with `corners` drawn (OpenCV's drawChessboardCorners) as a PNG;
/// throws RuntimeFailure when it cannot be written.
void WriteBoardPicture(const DepthFrame& frame, const BoardGeometry& board,
                       const std::vector<Eigen::Vector2d>& corners, const std::string& png_path);

}  // namespace kittwin::vision
