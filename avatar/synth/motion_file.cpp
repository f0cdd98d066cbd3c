#include <charconv>
#include <cmath>
#include <sstream>

#include "avatar/common/atomic_file.h"
#include "avatar/common/error.h"
#include "avatar/common/word_line_reader.h"
#include "avatar/synth/motion_track.h"
#include "avatar/synth/state_sequence.h"

namespace likeness::synth {
namespace {

constexpr long long kMaxPhones = 1'000'000;
constexpr double kMaxAngle = 90.0, kMaxFps = 1000.0;

void put(std::ostringstream& out, double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.write(buffer, result.ptr - buffer);
}

// The shared line reader plus this format's "key value" records.
class Reader : public WordLineReader {
 public:
  using WordLineReader::WordLineReader;

  long long count(const std::string& key, long long low, long long high) {
    line(key);
    expect_words(2, "'" + key + " <count>'");
    return integer(1, low, high, key);
  }

  double number(const std::string& key) {
    line(key);
    expect_words(2, "'" + key + " <value>'");
    return real(1, key);
  }
};

// The checks on a frame's values, shared by validate() and the reader.
std::string check_frame(double blink, const GazeAngles& gaze) {
  if (!(blink >= 0.0 && blink <= 1.0)) return "blink weight " + std::to_string(blink) + " is not in [0, 1]";
  if (!(std::abs(gaze.yaw) <= kMaxAngle) || !(std::abs(gaze.pitch) <= kMaxAngle))
    return "gaze angles must be finite and within +-90 degrees";
  return "";
}

}  // namespace

void validate(const MotionTrack& track, const std::string& where) {
  const auto bad = [&](const std::string& why) { throw Error(where + ": " + why); };
  if (!std::isfinite(track.fps) || !(track.fps > 0.0) || track.fps > kMaxFps)
    bad("frame rate " + std::to_string(track.fps) + " is not in (0, 1000]");
  if (track.frames() < 1 || track.frames() > kMaxMotionFrames) bad("frame count " + std::to_string(track.frames()) + " is not in 1..10000000");
  if (track.modes() < 1 || track.modes() > kMaxMotionModes) bad(std::to_string(track.modes()) + " modes, not 1..64");
  if (track.blink.size() != static_cast<size_t>(track.frames()) || track.gaze.size() != static_cast<size_t>(track.frames()))
    bad("blink and gaze need one value per frame (" + std::to_string(track.frames()) + "), have " +
        std::to_string(track.blink.size()) + " and " + std::to_string(track.gaze.size()));
  if (!track.alphas.allFinite()) bad("the motion parameters are not all finite");
  for (int f = 0; f < track.frames(); ++f)
    if (const std::string why = check_frame(track.blink[static_cast<size_t>(f)], track.gaze[static_cast<size_t>(f)]);
        !why.empty())
      bad("frame " + std::to_string(f) + ": " + why);
  if (!std::isfinite(track.timing.duration) || track.timing.duration < 0.0) bad("the audio duration is not >= 0");
  if (!track.timing.phones.empty()) {
    try {
      validate_timing(track.timing);
    } catch (const Error& e) {
      bad(e.what());
    }
  }
}

std::string format_motion_track(const MotionTrack& track) {
  validate(track, "motion track");
  std::ostringstream out;
  out << "likeness-motion " << kMotionFileVersion << "\nfps ";
  put(out, track.fps);
  out << "\nframes " << track.frames() << "\nmodes " << track.modes() << "\nduration ";
  put(out, track.timing.duration);
  out << "\nphones " << track.timing.phones.size() << '\n';
  for (const speech::TimedPhone& p : track.timing.phones) {
    out << "phone " << p.phone << ' ' << p.stress << ' ';
    put(out, p.start);
    out << ' ';
    put(out, p.end);
    out << '\n';
  }
  for (int f = 0; f < track.frames(); ++f) {
    out << "frame " << f;
    for (int k = 0; k < track.modes(); ++k) out << ' ', put(out, track.alphas(f, k));
    const GazeAngles& g = track.gaze[static_cast<size_t>(f)];
    out << ' ', put(out, track.blink[static_cast<size_t>(f)]);
    out << ' ', put(out, g.yaw);
    out << ' ', put(out, g.pitch);
    out << '\n';
  }
  out << "end\n";
  return out.str();
}

MotionTrack parse_motion_track(const std::string& text, const std::string& source_name) {
  Reader r(text, source_name);
  const auto& magic = r.line("likeness-motion");
  if (magic.size() != 2) r.fail("expected 'likeness-motion <version>'");
  const long long version = r.integer(1, 0, 1'000'000, "version");
  if (version != kMotionFileVersion)
    r.fail("version " + std::to_string(version) + " is not supported (this build reads version " +
           std::to_string(kMotionFileVersion) + ")");
  MotionTrack track;
  track.fps = r.number("fps");
  if (!(track.fps > 0.0) || track.fps > kMaxFps) r.fail("frame rate " + r.words()[1] + " is not in (0, 1000]");
  const int frames = static_cast<int>(r.count("frames", 1, kMaxMotionFrames));
  const int modes = static_cast<int>(r.count("modes", 1, kMaxMotionModes));
  track.timing.duration = r.number("duration");
  if (track.timing.duration < 0.0) r.fail("duration is negative");
  const long long phones = r.count("phones", 0, kMaxPhones);
  for (long long i = 0; i < phones; ++i) {
    r.line("phone");
    r.expect_words(5, "'phone <name> <stress> <start> <end>'");
    speech::TimedPhone p;
    p.phone = r.words()[1];
    p.stress = static_cast<int>(r.integer(2, 0, 2, "stress"));
    p.start = r.real(3, "phone start");
    p.end = r.real(4, "phone end");
    track.timing.phones.push_back(std::move(p));
  }
  if (!track.timing.phones.empty()) {
    try {
      validate_timing(track.timing);
    } catch (const Error& e) {
      r.fail(e.what());
    }
  }
  track.alphas.resize(frames, modes);
  track.blink.resize(static_cast<size_t>(frames));
  track.gaze.resize(static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    r.line("frame");
    r.expect_words(static_cast<size_t>(modes) + 5, "frame " + std::to_string(f) + " (index, alphas, blink, yaw, pitch)");
    if (r.words()[1] != std::to_string(f)) r.fail("expected frame " + std::to_string(f) + ", found " + r.words()[1]);
    for (int k = 0; k < modes; ++k) track.alphas(f, k) = r.real(static_cast<size_t>(k) + 2, "frame " + std::to_string(f) + " alpha");
    const size_t tail = static_cast<size_t>(modes) + 2;
    double& blink = track.blink[static_cast<size_t>(f)];
    GazeAngles& gaze = track.gaze[static_cast<size_t>(f)];
    blink = r.real(tail, "blink weight");
    gaze.yaw = r.real(tail + 1, "gaze yaw");
    gaze.pitch = r.real(tail + 2, "gaze pitch");
    if (const std::string why = check_frame(blink, gaze); !why.empty()) r.fail("frame " + std::to_string(f) + ": " + why);
  }
  r.line("end");
  r.expect_words(1, "'end'");
  if (!r.at_end()) r.fail("unexpected content after 'end'");
  return track;
}

void save_motion_track(const MotionTrack& track, const std::filesystem::path& path) {
  validate(track, "cannot save the motion track '" + path.string() + "'");
  const std::string text = format_motion_track(track);
  write_file_atomically(path, [&](std::ostream& out) { out << text; });
}

MotionTrack load_motion_track(const std::filesystem::path& path) {
  return parse_motion_track(read_file(path), path.string());
}

}  // namespace likeness::synth
