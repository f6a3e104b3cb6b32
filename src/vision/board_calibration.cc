#include "vision/board_calibration.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace kittwin::vision {
namespace {

cv::Mat ColourImage(const DepthFrame& f) {
  cv::Mat rgb(f.K.height, f.K.width, CV_8UC3, const_cast<uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

std::vector<cv::Point3f> ObjectPoints(const BoardGeometry& b) {
  std::vector<cv::Point3f> out;
  for (const Eigen::Vector3d& p : BoardCornerPoints(b))
    out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), 0.f);
  return out;
}

std::vector<cv::Point2f> ImagePoints(const std::vector<Eigen::Vector2d>& c) {
  std::vector<cv::Point2f> out;
  for (const auto& p : c) out.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()));
  return out;
}

Pose PoseFromRt(const cv::Mat& R, const cv::Mat& t) {
  Eigen::Matrix3d R_e;
  Eigen::Vector3d t_e;
  cv::cv2eigen(R, R_e);
  cv::cv2eigen(t, t_e);
  Pose X = Pose::Identity();
  X.linear() = R_e;
  X.translation() = t_e;
  return X;
}

// Mean pose (translation mean, rotation: the chordal mean's projection) and RMS spread.
void Spread(const std::vector<Pose>& X, Pose* mean, double* rms_m, double* rms_rad) {
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
  for (const Pose& x : X) {
    t += x.translation();
    M += x.linear();
  }
  t /= static_cast<double>(X.size());
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d R = svd.matrixU() * svd.matrixV().transpose();
  if (R.determinant() < 0) {
    Eigen::Matrix3d U = svd.matrixU();
    U.col(2) *= -1;
    R = U * svd.matrixV().transpose();
  }
  *mean = Pose::Identity();
  mean->linear() = R;
  mean->translation() = t;
  double sm = 0, sr = 0;
  for (const Pose& x : X) {
    sm += (x.translation() - t).squaredNorm();
    sr += std::pow(AngleBetween(x.linear(), R), 2);
  }
  *rms_m = std::sqrt(sm / X.size());
  *rms_rad = std::sqrt(sr / X.size());
}

}  // namespace

std::vector<Eigen::Vector3d> BoardCornerPoints(const BoardGeometry& b) {
  std::vector<Eigen::Vector3d> out;
  for (int j = 0; j < b.rows; ++j)
    for (int i = 0; i < b.cols; ++i)
      out.emplace_back((i - 0.5 * (b.cols - 1)) * b.square_m, (j - 0.5 * (b.rows - 1)) * b.square_m,
                       0.0);
  return out;
}

std::optional<std::vector<Eigen::Vector2d>> FindBoardCorners(const DepthFrame& frame,
                                                             const BoardGeometry& board) {
  const size_t n = static_cast<size_t>(frame.K.width) * frame.K.height * 3;
  if (frame.rgb.size() != n || n == 0) return std::nullopt;
  cv::Mat grey;
  cv::cvtColor(ColourImage(frame), grey, cv::COLOR_BGR2GRAY);
  std::vector<cv::Point2f> c;
  const cv::Size pattern(board.cols, board.rows);
  if (!cv::findChessboardCorners(grey, pattern, c,
                                 cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE))
    return std::nullopt;
  cv::cornerSubPix(grey, c, cv::Size(11, 11), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 1e-4));
  // OpenCV may start at either end of the board. The square diagonally outside corner 0 is
  // black on this board and its neighbour along the row white (BoardCornerPoints); the other
  // way round means the list runs from the last corner: reverse it.
  const cv::Point2f di = c[1] - c[0], dj = c[board.cols] - c[0];
  const auto grey_at = [&](const cv::Point2f& p, int* value) {
    const int u = static_cast<int>(std::lround(p.x)), v = static_cast<int>(std::lround(p.y));
    if (u < 0 || v < 0 || u >= grey.cols || v >= grey.rows) return false;
    *value = grey.at<uint8_t>(v, u);
    return true;
  };
  int outside = 0, beside = 0;
  if (!grey_at(c[0] - 0.5f * di - 0.5f * dj, &outside) ||
      !grey_at(c[0] + 0.5f * di - 0.5f * dj, &beside))
    return std::nullopt;
  if (outside > beside) std::reverse(c.begin(), c.end());
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : c) out.emplace_back(p.x, p.y);
  return out;
}

namespace {

// calibrateCamera (pinhole, no distortion) over the views in `use`; per-view RMS into `err`.
double FitIntrinsics(const std::vector<BoardView>& views, const std::vector<int>& use,
                     const BoardGeometry& board, const CameraIntrinsics& guess, cv::Mat* K,
                     std::vector<double>* err) {
  const std::vector<cv::Point3f> obj = ObjectPoints(board);
  std::vector<std::vector<cv::Point3f>> objs(use.size(), obj);
  std::vector<std::vector<cv::Point2f>> imgs;
  for (int k : use) imgs.push_back(ImagePoints(views[k].corners_px));
  *K = (cv::Mat_<double>(3, 3) << guess.fx, 0, guess.cx, 0, guess.fy, guess.cy, 0, 0, 1);
  cv::Mat dist = cv::Mat::zeros(5, 1, CV_64F), per_view;
  std::vector<cv::Mat> rvecs, tvecs;
  const int flags = cv::CALIB_USE_INTRINSIC_GUESS | cv::CALIB_ZERO_TANGENT_DIST |
                    cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2 | cv::CALIB_FIX_K3;
  const double rms = cv::calibrateCamera(objs, imgs, cv::Size(guess.width, guess.height), *K, dist,
                                         rvecs, tvecs, cv::noArray(), cv::noArray(), per_view,
                                         flags);
  err->assign(per_view.begin<double>(), per_view.end<double>());
  return rms;
}

}  // namespace

BoardCalibration CalibrateBoard(const std::vector<BoardView>& views, const BoardGeometry& board,
                                const CameraIntrinsics& guess) {
  BoardCalibration r;
  for (size_t k = 0; k < views.size(); ++k) r.used.push_back(static_cast<int>(k));
  if (views.size() < 3) {
    r.message = "needs at least 3 views of the board, has " + std::to_string(views.size());
    return r;
  }
  // Once: views whose own RMS exceeds 3x the median (and 0.5 px) are left out, then refitted.
  cv::Mat K;
  std::vector<double> err;
  r.reprojection_rms_px = FitIntrinsics(views, r.used, board, guess, &K, &err);
  std::vector<double> sorted = err;
  std::sort(sorted.begin(), sorted.end());
  const double limit = std::max(0.5, 3 * sorted[sorted.size() / 2]);
  std::vector<int> kept;
  for (size_t i = 0; i < err.size(); ++i)
    if (err[i] <= limit) kept.push_back(r.used[i]);
  if (kept.size() < r.used.size() && kept.size() >= 3) {
    r.used = kept;
    r.reprojection_rms_px = FitIntrinsics(views, r.used, board, guess, &K, &err);
  }
  r.K = guess;
  r.K.fx = K.at<double>(0, 0);
  r.K.fy = K.at<double>(1, 1);
  r.K.cx = K.at<double>(0, 2);
  r.K.cy = K.at<double>(1, 2);
  const std::vector<cv::Point3f> obj = ObjectPoints(board);
  const cv::Mat dist = cv::Mat::zeros(5, 1, CV_64F);
  std::vector<cv::Mat> R_BF, t_BF, R_CP, t_CP;
  for (int k : r.used) {
    cv::Mat rvec, tvec, R, Rf, tf;
    cv::solvePnP(obj, ImagePoints(views[k].corners_px), K, dist, rvec, tvec);
    cv::Rodrigues(rvec, R);
    r.X_CP.push_back(PoseFromRt(R, tvec));
    cv::eigen2cv(Eigen::Matrix3d(views[k].X_BF.linear()), Rf);
    cv::eigen2cv(Eigen::Vector3d(views[k].X_BF.translation()), tf);
    R_BF.push_back(Rf);
    t_BF.push_back(tf);
    R_CP.push_back(R);
    t_CP.push_back(tvec);
  }
  cv::Mat R_FC, t_FC;
  cv::calibrateHandEye(R_BF, t_BF, R_CP, t_CP, R_FC, t_FC, cv::CALIB_HAND_EYE_TSAI);
  r.X_FC = PoseFromRt(R_FC, t_FC);
  std::vector<Pose> X_BP;
  for (size_t i = 0; i < r.used.size(); ++i)
    X_BP.push_back(views[r.used[i]].X_BF * r.X_FC * r.X_CP[i]);
  Spread(X_BP, &r.X_BP, &r.hand_eye_rms_m, &r.hand_eye_rms_rad);
  r.ok = true;
  return r;
}

void WriteBoardPicture(const DepthFrame& frame, const BoardGeometry& board,
                       const std::vector<Eigen::Vector2d>& corners, const std::string& png_path) {
  cv::Mat img = ColourImage(frame);
  cv::drawChessboardCorners(img, cv::Size(board.cols, board.rows), ImagePoints(corners), true);
  if (!cv::imwrite(png_path, img)) throw RuntimeFailure("cannot write " + png_path);
}

}  // namespace kittwin::vision
