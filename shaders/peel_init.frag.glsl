#version 300 es
// Dual depth peeling (Bavoil & Myers 2008), pass 0: with MAX blending into an RG32F target
// this leaves (-nearest depth, farthest depth) of every pixel.
precision highp float;
layout(location = 0) out vec2 o_depth;
void main() { o_depth = vec2(-gl_FragCoord.z, gl_FragCoord.z); }
