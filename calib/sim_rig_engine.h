#pragma once
// The simulated rig's capture geometry rendered by the engine (engine/camera_view_pass.h): the
// surface mesh rasterised as the virtual camera sees it through the glass, with the projector's
// shadow map, instead of calib/sim_rig.cpp's per-pixel CPU ray cast. The frames are then formed
// by render_camera_frame (gamma, black level, ambient, blur, noise, 8 bits) exactly as for the
// CPU geometry, so the two renderers differ only in geometry, which is what the tests compare.
//
// What the engine approximates: each triangle corner is refracted exactly into both devices (as
// the CPU path does), but between corners the projector pixel is interpolated, where the CPU
// path projects each pixel's own surface point exactly. It is interpolated as homogeneous
// coordinates weighted by the corner's apparent depth in the projector (the paraxial apparent
// point is an affine function of the surface point, so that interpolation is exact for the
// apparent-surface model); only the exact refraction's departure from it over one triangle and
// the rasteriser's sub-pixel snapping remain. Measured on the nominal rig (prototype face, 800x600
// camera, 640x400 projector, lavapipe, tests/calib/sim_rig_engine_test.cpp), projector-coordinate
// difference over the lit pixels: median 0.0003 px, p99 0.0025 px; interpolating the projector
// pixel plainly linearly instead costs median 0.012 px, p99 0.067 px (weighting by the true depth:
// 0.006 / 0.032 px). The decoder's own error is 0.1 px.
//
// A projector with lens distortion: the engine knows only pinholes (engine/ stays free of lens
// models), so it is given the pinhole of the same focal lengths whose image covers the lens's
// whole field, and each lit pixel's pinhole coordinate is carried through the lens on the CPU
// (pinhole pixel -> ideal normalised -> distort -> pixel); pixels the lens puts outside its
// image are unlit.

#include <string>

#include "calib/sim_rig.h"

namespace likeness::engine {
class Context;
}

namespace likeness::calib {

// The capture's geometry from the engine: true_projector, lit, shade and camera_view as
// simulate_geometry fills them. Throws likeness::Error when the engine cannot render it.
SimCapture simulate_geometry_engine(engine::Context& context, const SimRig& rig, const Surface& surface);

// A GeometryRenderer that uses `context` (which must outlive it).
GeometryRenderer engine_geometry(engine::Context& context);

enum class SimRenderer { Cpu, Engine };

// "cpu" or "engine"; throws likeness::Error naming the text otherwise.
SimRenderer parse_sim_renderer(const std::string& name);

}  // namespace likeness::calib
