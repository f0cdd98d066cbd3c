#pragma once
// The HMM stage's training data when phone times are known from the audio (phone_stage.h): each
// phone of a clip becomes its own training utterance, the video frames inside its acoustic
// segment, so the states are learned within the phone (by default at fixed equal fractions of
// it, hmm/uniform_alignment.h, as HTK's HInit starts; or by Baum-Welch, as HRest goes on) instead
// of moving phone boundaries to wherever the video alone fits best.
//
// The frames are first upsampled from the video's 25 fps to 100 fps: GRID's phones are often
// 40-80 ms (1-2 video frames), too short for a 3-state model at 25 fps, and a 40 ms grid cannot
// place a boundary where the 10 ms acoustic alignment does. Interpolation adds no information;
// it lets the states sit where the sound says they are.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "avatar/hmm/model_set.h"
#include "avatar/speech/phone_timing.h"

namespace likeness::train {

// Rows sampled at `factor` times the rate, through every input row (row i -> row i * factor),
// by Catmull-Rom cubic interpolation (continuous slope; the end rows are repeated outside).
// (T - 1) * factor + 1 rows; a single row stays one row. Throws std::invalid_argument for factor < 1.
Eigen::MatrixXd upsample_frames(const Eigen::MatrixXd& frames, int factor);

// One utterance per phone: rows [round(start * fps), round(end * fps)) of `features` (frame j
// shows time j / fps), named models[i]. Phones past the end of the features are cut at it;
// phones left with no frame are dropped. models.size() must equal timing.phones.size().
std::vector<hmm::Utterance> phone_segments(const std::string& id, const Eigen::MatrixXd& features, double fps,
                                           const speech::PhoneTiming& timing, const std::vector<std::string>& models);

}  // namespace likeness::train
