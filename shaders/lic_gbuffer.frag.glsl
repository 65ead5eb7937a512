#version 300 es
// LIC, pass 1 (G-buffer) fragment stage. Target 0 (RGBA8): the screen-space images of the
// field frame, P(u).xy and P(w).xy, scaled together so the larger has length 1 (their ratio
// and the angle between them are what the streamlines need), stored as 0.5 + 0.5 x.
// Target 1 (RGBA8): R the noise, G = N / 255, B the sheet (u_sheet), A = 1 (covered). The noise is value noise of
// the object-space position, so it sticks to the surface when the camera turns; its cell
// (u_noise_freq) is about 1.5 pixels at the surface's distance.
precision highp float;
precision highp int;

uniform mat4 u_proj;
uniform vec2 u_viewport;     // framebuffer pixels
uniform float u_noise_freq;  // noise cells per object-space unit
uniform float u_n;           // the field's N (at most 255 is stored)
uniform float u_sheet;       // which drawn layer this is, k / 255: streamlines stay on one

in vec3 v_pos_view;
in vec3 v_u_view;
in vec3 v_w_view;
in vec3 v_pos_object;

layout(location = 0) out vec4 o_basis;
layout(location = 1) out vec4 o_noise;

// Derivative of the pixel position when the view-space point p moves along t.
vec2 screen_direction(vec3 p, vec3 t) {
  vec4 c = u_proj * vec4(p, 1.0);
  vec4 d = u_proj * vec4(t, 0.0);
  return (d.xy * c.w - c.xy * d.w) / (c.w * c.w) * 0.5 * u_viewport;
}

uint hash3(ivec3 i) {
  uvec3 q = uvec3(i) * uvec3(1597334673u, 3812015801u, 2798796415u);
  uint n = (q.x ^ q.y ^ q.z) * 1597334673u;
  n ^= n >> 16;
  n *= 0x7feb352du;
  n ^= n >> 15;
  return n;
}

// Binary lattice values (high contrast, like the white noise of classic LIC), smoothly
// interpolated so the noise has no pixel-scale staircase.
float value_noise(vec3 p) {
  vec3 c = floor(p);
  vec3 f = p - c;
  f = f * f * (3.0 - 2.0 * f);
  ivec3 i = ivec3(c);
  float v[8];
  for (int k = 0; k < 8; ++k) v[k] = float(hash3(i + ivec3(k & 1, (k >> 1) & 1, k >> 2)) >> 31);
  float x00 = mix(v[0], v[1], f.x), x10 = mix(v[2], v[3], f.x);
  float x01 = mix(v[4], v[5], f.x), x11 = mix(v[6], v[7], f.x);
  return mix(mix(x00, x10, f.y), mix(x01, x11, f.y), f.z);
}

void main() {
  vec2 a = screen_direction(v_pos_view, v_u_view);
  vec2 b = screen_direction(v_pos_view, v_w_view);
  float m = max(max(length(a), length(b)), 1e-20);
  o_basis = 0.5 + 0.5 * vec4(a / m, b / m);
  o_noise = vec4(value_noise(v_pos_object * u_noise_freq), min(u_n, 255.0) / 255.0, u_sheet, 1.0);
}
