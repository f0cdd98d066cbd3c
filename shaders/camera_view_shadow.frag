#version 460
// The projector's shadow map for the camera view: the nearest surface distance per projector
// pixel (the depth test keeps the nearest; -1 where no surface is, from the clear).
layout(location = 5) noperspective in float v_projector_distance;
layout(location = 0) out float distance_out;

void main() { distance_out = v_projector_distance; }
