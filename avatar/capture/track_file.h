#pragma once
// The track file: one clip's landmarks, binary, all numbers little-endian.
//
//   offset        size  field
//   0             14    magic, the ASCII bytes "likeness-track" (no terminator)
//   14            4     u32 version, 1
//   18            4     u32 L, length of the clip id, 1..255
//   22            L     clip id, printable ASCII
//   22+L          4     u32 F, frame count, 1..1000000
//   26+L          4     u32 P, point count, 68 (iBUG 300-W layout)
//   30+L          4     f32 fps, finite and > 0
//   34+L          F records of 1 + 8P bytes:
//                   u8 status (0 tracked, 1 interpolated, 2 lost; see clip_track.h)
//                   P x (f32 x, f32 y), pixels of the video frame, x right, y down, finite;
//                   all zero on lost frames
//   the file ends right after the last record (34 + L + F(1 + 8P) bytes; 40.9 kB for GRID).
//
// Loading validates every field and the exact size, and throws likeness::Error naming the file
// and what is wrong (bad magic, a newer version, truncation, trailing bytes, counts, a status byte,
// a non-finite value). Saving is atomic (temporary file, then rename).
#include <filesystem>
#include <string>
#include <string_view>

#include "avatar/capture/clip_track.h"

namespace likeness::capture {

inline constexpr char kTrackMagic[] = "likeness-track";  // written without the terminator
inline constexpr uint32_t kTrackVersion = 1;

std::string format_track(const ClipTrack& track);  // the bytes of the file
ClipTrack parse_track(std::string_view bytes, const std::string& source_name);

void save_track(const ClipTrack& track, const std::filesystem::path& path);
ClipTrack load_track(const std::filesystem::path& path);

}  // namespace likeness::capture
