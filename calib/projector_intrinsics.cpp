#include "calib/projector_intrinsics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "avatar/common/error.h"

namespace likeness::calib {
namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Projector coordinate of a camera-image corner: a homography fitted (RANSAC, then least squares
// on its inliers) to the decoded pixels around it. False when too few pixels decoded there.
bool corner_in_projector(const DecodeResult& decode, const Vec2& corner, const CornerOptions& o, Vec2& out) {
  const int cx = int(std::lround(corner.x())), cy = int(std::lround(corner.y()));
  std::vector<cv::Point2f> cam, proj;
  const int r = o.window_px;
  for (int y = std::max(0, cy - r); y <= std::min(decode.valid.rows - 1, cy + r); ++y)
    for (int x = std::max(0, cx - r); x <= std::min(decode.valid.cols - 1, cx + r); ++x) {
      if (!decode.valid.at<uint8_t>(y, x)) continue;
      const auto p = decode.projector.at<cv::Vec2f>(y, x);
      cam.emplace_back(float(x), float(y));
      proj.emplace_back(p[0], p[1]);
    }
  const double window = double(2 * r + 1) * (2 * r + 1);
  if (double(cam.size()) < o.min_valid_share * window) return false;
  const cv::Mat H = cv::findHomography(cam, proj, cv::RANSAC, o.homography_ransac_px);
  if (H.empty()) return false;
  const cv::Vec3d q = cv::Matx33d(H) * cv::Vec3d(corner.x(), corner.y(), 1.0);
  if (!(std::abs(q[2]) > 1e-12)) return false;
  out = Vec2(q[0] / q[2], q[1] / q[2]);
  return std::isfinite(out.x()) && std::isfinite(out.y());
}

}  // namespace

BoardCorners locate_projector_corners(const std::vector<cv::Mat>& frames, const GrayCode& code,
                                      const Checkerboard& board, const CornerOptions& o, const std::string& name) {
  board.check();
  if (int(frames.size()) != code.frame_count())
    throw Error("board pose " + name + ": expected " + std::to_string(code.frame_count()) + " frames for a " +
                std::to_string(code.width) + "x" + std::to_string(code.height) + " projector, got " +
                std::to_string(frames.size()));
  BoardCorners out;
  out.name = name;
  const cv::Size pattern(board.inner_columns, board.inner_rows);
  std::vector<cv::Point2f> found;
  if (frames[0].empty() || frames[0].type() != CV_8U) throw Error("board pose " + name + ": frame 0 is not 8-bit grey");
  out.board_found = cv::findChessboardCorners(frames[0], pattern, found,
                                              cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE);
  if (!out.board_found) {
    out.problem = "the camera does not see all " + std::to_string(board.inner_columns) + "x" +
                  std::to_string(board.inner_rows) + " inner corners in the white frame";
    return out;
  }
  cv::cornerSubPix(frames[0], found, cv::Size(5, 5), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 50, 1e-3));
  DecodeResult decode;
  try {
    decode = decode_gray_code(frames, code, o.decode);
  } catch (const Error& e) {
    out.problem = e.what();
    return out;
  }
  for (size_t k = 0; k < found.size(); ++k) {
    const Vec2 c(found[k].x, found[k].y);
    Vec2 p;
    if (!corner_in_projector(decode, c, o, p)) { ++out.corners_without_decode; continue; }
    out.corner.push_back(int(k));
    out.camera.push_back(c);
    out.projector.push_back(p);
  }
  if (out.corner.empty()) out.problem = "no corner has enough decoded pixels around it";
  return out;
}

ProjectorIntrinsics calibrate_projector_intrinsics(const std::vector<BoardCorners>& poses, const Checkerboard& board,
                                                   int width, int height, const IntrinsicsOptions& o) {
  board.check();
  if (width < 16 || height < 16) throw Error("projector intrinsics: projector size " + std::to_string(width) + "x" +
                                             std::to_string(height) + " is not usable");
  ProjectorIntrinsics result;
  std::vector<std::vector<cv::Point3f>> object;
  std::vector<std::vector<cv::Point2f>> image;
  for (const auto& pose : poses) {
    const std::string label = pose.name.empty() ? "pose " + std::to_string(&pose - poses.data()) : pose.name;
    if (!pose.problem.empty()) { result.dropped.push_back(label + ": " + pose.problem); continue; }
    const double share = double(pose.corner.size()) / board.corner_count();
    if (share < o.min_corner_share) {
      result.dropped.push_back(label + ": only " + std::to_string(pose.corner.size()) + " of " +
                               std::to_string(board.corner_count()) +
                               " corners have decoded light around them (the projector must light the whole board)");
      continue;
    }
    std::vector<cv::Point3f> obj;
    std::vector<cv::Point2f> img;
    for (size_t i = 0; i < pose.corner.size(); ++i) {
      const Vec3 c = board.corner(pose.corner[i]);
      obj.emplace_back(float(c.x()), float(c.y()), 0.0f);
      img.emplace_back(float(pose.projector[i].x()), float(pose.projector[i].y()));
    }
    object.push_back(std::move(obj));
    image.push_back(std::move(img));
    result.corners += int(pose.corner.size());
  }
  result.poses = int(object.size());
  if (result.poses < o.min_poses) {
    std::string why = "projector intrinsics: " + std::to_string(result.poses) + " usable board poses, need at least " +
                      std::to_string(o.min_poses) + " (a plane seen in fewer poses cannot fix focal lengths and centre)";
    for (const auto& d : result.dropped) why += "; " + d;
    throw Error(why);
  }
  // Tangential terms stay zero even with the distortion solved: on a narrow projector lens p1, p2
  // shift the image almost uniformly, like the principal point, and freeing them pushed the
  // centre's uncertainty past the 3% limit on the simulated bench; k3 is fixed as usual.
  int flags = cv::CALIB_FIX_K3 | cv::CALIB_ZERO_TANGENT_DIST;
  if (!o.solve_distortion) flags |= cv::CALIB_FIX_K1 | cv::CALIB_FIX_K2;
  cv::Mat K, dist, std_intr, std_extr, per_view;
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    result.rms_px = cv::calibrateCamera(object, image, cv::Size(width, height), K, dist, rvecs, tvecs, std_intr, std_extr,
                                        per_view, flags,
                                        cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-12));
  } catch (const cv::Exception& e) {
    throw Error(std::string("projector intrinsics: the calibration failed (") + e.err + ")");
  }
  auto& in = result.intrinsics;
  in = {width, height, K.at<double>(0, 0), K.at<double>(1, 1), K.at<double>(0, 2), K.at<double>(1, 2)};
  for (int i = 0; i < 5 && i < int(dist.total()); ++i) in.distortion[size_t(i)] = dist.at<double>(i);
  result.fx_std = std_intr.at<double>(0);
  result.fy_std = std_intr.at<double>(1);
  result.cx_std = std_intr.at<double>(2);
  result.cy_std = std_intr.at<double>(3);
  for (size_t a = 0; a < rvecs.size(); ++a)
    for (size_t b = a + 1; b < rvecs.size(); ++b) {
      cv::Matx33d Ra, Rb;
      cv::Rodrigues(rvecs[a], Ra);
      cv::Rodrigues(rvecs[b], Rb);
      const double c = std::clamp(Ra(0, 2) * Rb(0, 2) + Ra(1, 2) * Rb(1, 2) + Ra(2, 2) * Rb(2, 2), -1.0, 1.0);
      result.tilt_spread_deg = std::max(result.tilt_spread_deg, std::acos(c) * 180.0 / 3.14159265358979323846);
    }
  std::vector<std::string> reasons;
  const double focal_rel = std::max(result.fx_std / in.fx, result.fy_std / in.fy);
  if (!(focal_rel <= o.max_focal_std))
    reasons.push_back("the focal length is uncertain by " + fixed(100 * focal_rel, 2) + "% (limit " +
                      fixed(100 * o.max_focal_std, 2) + "%)");
  const double centre_rel = std::max(result.cx_std / width, result.cy_std / height);
  if (!(centre_rel <= o.max_centre_std))
    reasons.push_back("the principal point is uncertain by " + fixed(100 * centre_rel, 2) + "% of the image (limit " +
                      fixed(100 * o.max_centre_std, 2) + "%)");
  if (!(result.tilt_spread_deg >= o.min_tilt_spread_deg))
    reasons.push_back("the boards' normals differ by at most " + fixed(result.tilt_spread_deg, 1) + " degrees (need " +
                      fixed(o.min_tilt_spread_deg, 0) + ")");
  if (!(result.rms_px <= o.max_rms_px))
    reasons.push_back("the corners reproject with " + fixed(result.rms_px, 3) + " px RMS (limit " + fixed(o.max_rms_px, 2) + ")");
  // A free k1, k2 fitted to boards that do not reach the image's corners can bend back inside it.
  if (const std::string fold = check_distortion(in); !fold.empty()) reasons.push_back(fold);
  if (!reasons.empty()) {
    std::string why = "projector intrinsics refused: ";
    for (size_t i = 0; i < reasons.size(); ++i) why += (i ? "; " : "") + reasons[i];
    why += ". Hold the board tilted 20 to 40 degrees in different directions across the projector's image";
    throw Error(why);
  }
  return result;
}

}  // namespace likeness::calib
