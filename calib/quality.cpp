#include "calib/quality.h"

#include <cstdio>

namespace likeness::calib {
namespace {

std::string format(const char* fmt, double a, double b) {
  char text[200];
  std::snprintf(text, sizeof text, fmt, a, b);
  return text;
}

}  // namespace

Quality grade_quality(const QualityInputs& in, const QualityRules& rules) {
  Quality q;
  if (in.decode_valid_share < rules.min_decode_valid_share)
    q.reasons.push_back(format("only %.0f%% of the lit camera pixels decoded (need %.0f%%): focus the camera, "
                               "darken the room or raise the exposure",
                               100 * in.decode_valid_share, 100 * rules.min_decode_valid_share));
  if (in.reproj_rms_px > rules.max_reproj_rms_px)
    q.reasons.push_back(format("reprojection RMS %.2f px is above %.2f px", in.reproj_rms_px, rules.max_reproj_rms_px));
  if (in.inlier_share < rules.min_inlier_share)
    q.reasons.push_back(format("only %.0f%% of the correspondences fit the projector model (need %.0f%%)",
                               100 * in.inlier_share, 100 * rules.min_inlier_share));
  if (in.correspondences < rules.min_correspondences)
    q.reasons.push_back(format("%.0f correspondences, at least %.0f wanted", in.correspondences,
                               rules.min_correspondences));
  if (in.decode_scatter_px > rules.max_decode_scatter_px)
    q.reasons.push_back(format("decoded codes scatter %.2f px about the local surface (at most %.2f): the finest "
                               "stripes are not resolved; focus the camera and projector, reduce noise",
                               in.decode_scatter_px, rules.max_decode_scatter_px));
  if (in.uncertain_lsb_share > rules.max_uncertain_lsb_share)
    q.reasons.push_back(format("the finest stripes were unreadable on %.0f%% of the decoded pixels (at most %.0f%%): "
                               "the capture is too blurred or noisy for full resolution",
                               100 * in.uncertain_lsb_share, 100 * rules.max_uncertain_lsb_share));
  q.good = q.reasons.empty();
  q.grade = q.good ? "good" : "low";
  return q;
}

}  // namespace likeness::calib
