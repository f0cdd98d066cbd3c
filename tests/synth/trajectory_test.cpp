// MLPG trajectories from the planted set: near the state means in the middle of long states,
// smooth, the step function without dynamics, and the same shape at 25 and 50 fps.
#include <gtest/gtest.h>

#include <cmath>

#include "avatar/common/error.h"
#include "avatar/synth/trajectory.h"
#include "tests/synth/planted_synth.h"

namespace likeness::synth {
namespace {

Eigen::MatrixXd trajectory(double fps, double model_fps = kModelFps, double dynamic_weight = 1.0,
                           double spline_weight = kSplineWeight) {
  TrajectoryOptions options;
  options.fps = fps;
  options.model_fps = model_fps;
  options.dynamic_weight = dynamic_weight;
  options.spline_weight = spline_weight;
  return generate_trajectory(testing::planted_set(), state_sequence(testing::planted_set(), testing::planted_timing()),
                             options);
}

double max_second_difference(const Eigen::MatrixXd& c) {
  double out = 0.0;
  for (Eigen::Index t = 1; t + 1 < c.rows(); ++t)
    out = std::max(out, (c.row(t + 1) - 2.0 * c.row(t) + c.row(t - 1)).cwiseAbs().maxCoeff());
  return out;
}

// The part of a trajectory a 3-tap binomial smoother removes (what ripple is made of).
double high_pass_rms(const Eigen::MatrixXd& c) {
  double sum = 0.0;
  for (Eigen::Index t = 1; t + 1 < c.rows(); ++t)
    sum += (0.5 * c.row(t) - 0.25 * (c.row(t - 1) + c.row(t + 1))).squaredNorm();
  return std::sqrt(sum / static_cast<double>(c.rows()));
}

// The largest difference between frames showing the same time: frame k of `slow` and frame
// ratio * k of `fast`.
double same_time_difference(const Eigen::MatrixXd& slow, const Eigen::MatrixXd& fast, int ratio) {
  double out = 0.0;
  for (Eigen::Index k = 0; k < slow.rows() && ratio * k < fast.rows(); ++k)
    out = std::max(out, (fast.row(ratio * k) - slow.row(k)).cwiseAbs().maxCoeff());
  return out;
}

TEST(Trajectory, FrameCountsAndSampling) {
  EXPECT_EQ(frame_count(7.2, 25.0), 180);
  EXPECT_EQ(frame_count(1.0, 30.0), 30);
  EXPECT_EQ(frame_count(1.01, 30.0), 31);
  EXPECT_EQ(frame_count(0.0, 60.0), 1);
  EXPECT_THROW(frame_count(1.0, 0.0), Error);
  const StateSequence seq = state_sequence(testing::planted_set(), testing::planted_timing());
  const std::vector<int> states = frame_states(seq, 25.0, 180);
  EXPECT_EQ(states.front(), 0);
  EXPECT_EQ(states[30], 3);  // 1.2 s: B's first state begins
  EXPECT_EQ(states[29], 2);
  EXPECT_EQ(states.back(), 9);
  const Eigen::MatrixXd c = trajectory(25.0);
  EXPECT_EQ(c.rows(), 180);
  EXPECT_EQ(c.cols(), 2);
}

TEST(Trajectory, PassesNearTheMeansOfLongStatesAndIsSmooth) {
  const hmm::ModelSet set = testing::planted_set();
  const StateSequence seq = state_sequence(set, testing::planted_timing());
  const double fps = 25.0;
  const Eigen::MatrixXd c = trajectory(fps);
  const Eigen::MatrixXd steps = state_means(set, seq, fps);
  ASSERT_TRUE(c.allFinite());
  int long_states = 0;
  for (const TimedState& s : seq.states) {
    if (s.end - s.start < 1.0) continue;  // long: >= 25 frames, over 5 decay lengths
    ++long_states;
    const Eigen::Index middle = static_cast<Eigen::Index>(std::lround(0.5 * (s.start + s.end) * fps));
    const Eigen::VectorXd mean = set.states[static_cast<size_t>(s.pool_state)].mean.head(2);
    EXPECT_LT((c.row(middle).transpose() - mean).cwiseAbs().maxCoeff(), 0.1)
        << "state " << s.pool_state << " at frame " << middle << ": " << c.row(middle) << " vs " << mean.transpose();
  }
  EXPECT_EQ(long_states, 3);  // B's two states and AA1's second
  // Smooth: the step function's second difference is as large as its largest jump (3 here);
  // the trajectory's is a small fraction of it.
  const double jump = max_second_difference(steps);
  EXPECT_GE(jump, 3.0 - 1e-12);
  EXPECT_LT(max_second_difference(c), 0.05 * jump);
}

TEST(Trajectory, ZeroDynamicWeightIsTheStepFunctionAndSmoothingChangesIt) {
  const hmm::ModelSet set = testing::planted_set();
  const StateSequence seq = state_sequence(set, testing::planted_timing());
  const Eigen::MatrixXd steps = state_means(set, seq, 25.0);
  EXPECT_LT((trajectory(25.0, kModelFps, 0.0) - steps).cwiseAbs().maxCoeff(), 1e-12);
  // Negative control: the trajectory departs from the steps at the boundaries.
  EXPECT_GT((trajectory(25.0) - steps).cwiseAbs().maxCoeff(), 0.5);
}

TEST(Trajectory, TheSplineTermRemovesTheRippleOfTheBlindFrequencies) {
  // Pure ML with training's regression windows keeps the steps' content where the windows are
  // blind (mlpg.h) and is far from smooth; the spline term removes it.
  const Eigen::MatrixXd with = trajectory(25.0), pure = trajectory(25.0, kModelFps, 1.0, 0.0);
  EXPECT_GT(max_second_difference(pure), 0.3 * 3.0);
  EXPECT_LT(max_second_difference(with), 0.2 * max_second_difference(pure));
  EXPECT_LT(high_pass_rms(with), 0.5 * high_pass_rms(pure));
  // Away from the ripple the two agree: the spline term barely moves the fit to the means.
  const hmm::ModelSet set = testing::planted_set();
  const Eigen::MatrixXd steps = state_means(set, state_sequence(set, testing::planted_timing()), 25.0);
  EXPECT_LT((with - steps).norm(), 1.1 * (pure - steps).norm());
}

TEST(Trajectory, SameShapeAtTwentyFiveAndFiftyFps) {
  const Eigen::MatrixXd c25 = trajectory(25.0), c50 = trajectory(50.0);
  ASSERT_EQ(c50.rows(), 2 * c25.rows());
  const double scaled = same_time_difference(c25, c50, 2);
  EXPECT_LT(scaled, 0.05 * 3.0);  // of the 3-unit range
  // Negative control: treating the model as if trained at 50 fps (no rescaling of the delta
  // statistics) smooths a quarter as much in the delta term and changes the shape.
  EXPECT_GT(same_time_difference(c25, trajectory(50.0, 50.0), 2), 3.0 * scaled);
  // 30 and 60 fps: the same, compared at the times both show.
  EXPECT_LT(same_time_difference(trajectory(30.0), trajectory(60.0), 2), 0.05 * 3.0);
  // 25 and 75 fps.
  EXPECT_LT(same_time_difference(c25, trajectory(75.0), 3), 0.05 * 3.0);
}

// Below the model's rate the trajectory is generated at the model's rate and sampled: a 100 fps
// model asked for 25 fps gives exactly every 4th frame of its own 100 fps trajectory (so the
// output does not depend on squeezing 100 fps dynamics into 25 fps windows), and 40 fps lands
// between model frames, linearly.
TEST(Trajectory, BelowTheModelRateFramesAreSampledFromTheModelRate) {
  const Eigen::MatrixXd fine = trajectory(100.0, 100.0), coarse = trajectory(25.0, 100.0);
  ASSERT_EQ(coarse.rows(), frame_count(testing::planted_timing().duration, 25.0));
  EXPECT_EQ(same_time_difference(coarse, fine, 4), 0.0);
  const Eigen::MatrixXd forty = trajectory(40.0, 100.0);
  // Frame 1 of 40 fps shows 25 ms: halfway between 100 fps frames 2 and 3.
  EXPECT_LT((forty.row(1) - 0.5 * (fine.row(2) + fine.row(3))).cwiseAbs().maxCoeff(), 1e-12);
  // Negative control: the same states read as a 25 fps model give another trajectory, so the
  // comparison above can tell the paths apart.
  EXPECT_GT((coarse - trajectory(25.0, 25.0)).cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Trajectory, OptionsOutOfRangeAreErrors) {
  EXPECT_THROW(trajectory(-1.0), Error);
  EXPECT_THROW(trajectory(25.0, 0.0), Error);
  EXPECT_THROW(trajectory(25.0, kModelFps, -1.0), Error);
  EXPECT_THROW(trajectory(25.0, kModelFps, 1.0, -0.5), Error);
  hmm::ModelSet bad = testing::planted_set();
  bad.dim = 5;
  EXPECT_THROW(generate_trajectory(bad, state_sequence(testing::planted_set(), testing::planted_timing())), Error);
}

}  // namespace
}  // namespace likeness::synth
