#include "avatar/synth/synthesize.h"

#include "avatar/synth/state_sequence.h"

namespace likeness::synth {

MotionTrack synthesize_motion(const hmm::ModelSet& set, const speech::PhoneTiming& timing,
                              const SynthesisOptions& options) {
  const StateSequence sequence = state_sequence(set, timing);
  TrajectoryOptions trajectory;
  trajectory.fps = options.fps;
  trajectory.model_fps = set.feature_fps;  // the rate its delta features were computed at
  trajectory.dynamic_weight = options.dynamic_weight;

  MotionTrack track;
  track.fps = options.fps;
  track.timing = timing;
  track.timing.duration = sequence.duration;
  track.alphas = generate_trajectory(set, sequence, trajectory);
  const int frames = track.frames();
  const double covered = frames / options.fps;  // schedules run to the end of the last frame

  track.blink = blink_weights(blink_schedule(covered, options.blink, options.seed), options.blink, options.fps, frames);
  // A different stream for the gaze, so that changing blink parameters leaves the gaze alone.
  const std::uint32_t gaze_seed = options.seed ^ 0x9e3779b9u;
  const std::vector<ModeSpan> modes = modes_from_timing(timing, options.listening_pause);
  const std::vector<Saccade> saccades = gaze_schedule(covered, modes, options.gaze, gaze_seed);
  track.gaze = gaze_frames(saccades, options.fps, frames);
  validate(track, "synthesized motion");
  return track;
}

}  // namespace likeness::synth
