#pragma once
// dlib's HOG frontal face detector, read from the plain serialisation embedded at build time
// (frontal_detector_embed.cpp says why: dlib's own get_frontal_face_detector() decompresses it,
// 0.75 s per call). Private to avatar/photo: it exposes dlib types.
#include <cstddef>
#include <span>

#include <dlib/image_processing/frontal_face_detector.h>

namespace likeness::photo {

// A copy of the detector (dlib's detector is used through a non-const call operator, so each
// caller gets its own; the copy is cheap next to a detection). Safe to call from any thread.
dlib::frontal_face_detector frontal_face_detector();

// The embedded bytes (dlib::serialize of dlib::get_frontal_face_detector() at build time).
std::span<const unsigned char> frontal_detector_bytes();

}  // namespace likeness::photo
