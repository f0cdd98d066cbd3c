#pragma once
// The training report's pictures (report_stage.h writes them as PNG files and links them), each
// from the model's own data, drawn with plot.h. All return an 8-bit BGR image.
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "avatar/common/plot.h"

#include "avatar/mesh/mesh.h"
#include "avatar/motion/basis_file.h"
#include "avatar/train/hmm_stage.h"

namespace likeness::train {

// Bars: each mode's share of the displacement variance (%); line: the cumulative share.
cv::Mat draw_variance_figure(const Eigen::VectorXd& variances, double total_variance);

// One panel per mode (3 columns): the prototype's triangles (x, y, y up) in grey and, at the 68
// landmark vertices, arrows of `amplitudes[k]` times psi_k (the basis is per unit alpha; the
// caller passes a typical signed alpha). Each panel magnifies its arrows by a 1-2-5 factor that
// makes the longest about 30 pixels and says so in its title, with the true longest length:
// later modes move the face by a millimetre or less and would otherwise be invisible.
cv::Mat draw_modes_figure(const mesh::Mesh& prototype, const motion::Basis& basis, const Eigen::VectorXd& amplitudes,
                          const Eigen::VectorXd& variance_share);

// Log-likelihood per frame of every Baum-Welch pass in order, a colour per stage (the step
// name without its "k/n"), dashed rules at the stage boundaries; the dev clips' scores of the
// final monophone and tied sets as squares at their stages' last passes.
cv::Mat draw_likelihood_figure(const std::vector<PassLog>& passes, double dev_monophone_ll, double dev_tied_ll);

// A labelled span of frames [first, end) (fractions allowed: the align file's times).
using FrameSpan = plot::LabelledSpan;

// The first `modes_shown` alpha_k over the clip's frames, over two bands: the words of the
// corpus's align file and the phones of a forced alignment.
cv::Mat draw_alpha_figure(const std::string& clip_id, const Eigen::MatrixXd& alphas, int modes_shown,
                          const std::vector<FrameSpan>& words, const std::vector<FrameSpan>& phones);

}  // namespace likeness::train
