#pragma once
// The whole of facial motion synthesis for one utterance (paper, sections 4 and 5.2): the phone
// timing becomes tied triphone states, MLPG gives the alpha trajectories at the output rate,
// and seeded blinks and gaze are added. The result is a MotionTrack (motion_track.h).
#include <cstdint>

#include "avatar/hmm/model_set.h"
#include "avatar/speech/phone_timing.h"
#include "avatar/synth/blink.h"
#include "avatar/synth/gaze.h"
#include "avatar/synth/motion_track.h"
#include "avatar/synth/trajectory.h"

namespace likeness::synth {

struct SynthesisOptions {
  double fps = 30.0;             // output frame rate
  double dynamic_weight = 1.0;   // TrajectoryOptions::dynamic_weight
  std::uint32_t seed = 1;        // blinks and gaze; the same seed gives the same track
  BlinkParams blink;
  GazeParams gaze;
  double listening_pause = 1.0;  // s of silence after which the gaze is in listening mode
};

// Throws likeness::Error for a timing that breaks the contract, a set that cannot answer for a
// phone, or options out of range.
MotionTrack synthesize_motion(const hmm::ModelSet& set, const speech::PhoneTiming& timing,
                              const SynthesisOptions& options = {});

}  // namespace likeness::synth
