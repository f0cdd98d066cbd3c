#pragma once
// A synthesized motion track: per output frame the N motion parameters alpha (paper, equation
// 1), the blink blend weight and the gaze angles, plus the phone timing they were made from
// (what the audio says when), so a player can check the track against its audio. On disk a
// versioned text format (numbers in shortest round-trip form, so a save-load cycle is exact):
//
//   likeness-motion 1
//   fps R                                  output frame rate, 0 < R <= 1000
//   frames F                               1 .. 10,000,000
//   modes N                                motion parameters per frame, 1 .. 64
//   duration S                             seconds of audio (PhoneTiming::duration), >= 0
//   phones P                               0 .. 1,000,000, then P lines:
//   phone NAME STRESS START END            a CMU phone or SIL, stress 0..2, seconds
//   frame i a_1 .. a_N BLINK YAW PITCH     F lines, i = 0..F-1: alphas, blink weight in [0, 1],
//                                          gaze yaw and pitch in degrees, |angle| <= 90
//   end
//
// Blank lines and lines starting with '#' are ignored. Loading checks everything (magic,
// version, counts, values per line, finite numbers, ranges, frame numbering, the phone-timing
// contract of state_sequence.h, the closing "end" so a truncated file is caught, nothing after
// it) and throws likeness::Error "<file>:<line>: <cause>". Saving validates first and writes
// atomically (a temporary beside the file, renamed into place).
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "avatar/speech/phone_timing.h"
#include "avatar/synth/gaze.h"

namespace likeness::synth {

inline constexpr int kMotionFileVersion = 1;
inline constexpr int kMaxMotionModes = 64;
inline constexpr int kMaxMotionFrames = 10'000'000;

struct MotionTrack {
  double fps = 0.0;
  Eigen::MatrixXd alphas;        // frames x N
  std::vector<double> blink;     // per frame, 0 open .. 1 closed
  std::vector<GazeAngles> gaze;  // per frame, degrees (gaze.h for the axes)
  speech::PhoneTiming timing;    // may have no phones (a track made without speech)

  int frames() const { return static_cast<int>(alphas.rows()); }
  int modes() const { return static_cast<int>(alphas.cols()); }
};

// Every invariant above; throws likeness::Error("<where>: <cause>").
void validate(const MotionTrack& track, const std::string& where);

std::string format_motion_track(const MotionTrack& track);
MotionTrack parse_motion_track(const std::string& text, const std::string& source_name);

void save_motion_track(const MotionTrack& track, const std::filesystem::path& path);
MotionTrack load_motion_track(const std::filesystem::path& path);

}  // namespace likeness::synth
