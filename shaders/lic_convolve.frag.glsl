#version 300 es
// LIC, pass 2: line integral convolution in screen space (Cabral & Leedom 1993) of the
// G-buffer's surface noise along the field's streamlines, with their periodic motion filter:
// the kernel is a Hann window times a sawtooth ramp whose phase moves with time, so bright
// streaks travel downstream and opposite flows look different (a ramp, unlike a symmetric
// ripple, also shows the direction in a still frame).
// Streamlines: from each pixel, u_steps steps of u_step pixels forward and backward; at each
// step the N directions cos(2 pi j/N) P(u) + sin(2 pi j/N) P(w) are compared with the previous
// step in the face's own angle (intrinsic, so the projection's shear does not bias the choice)
// and the nearest is followed: an N-RoSy gives continuous streamlines. All N directions are
// shown: N even has N/2 line families (j and j + N/2 are one line), N odd has N; up to
// u_max_families evenly spread families are averaged (a crosshatch for N = 4).
// A streamline ends where the surface under it changes: another sheet (layer), or a jump in
// depth (a silhouette of the same sheet over a farther part of it), so streaks never smear
// across an occlusion boundary.
// Output R: LIC intensity in [0, 1] (0.5 = mean), contrast-stretched by u_contrast.
precision highp float;
precision highp int;

uniform sampler2D u_basis;  // lic_gbuffer.frag.glsl target 0 (nearest)
uniform sampler2D u_noise;  // target 1 (linear: smooth noise between pixel centres)
uniform sampler2D u_depth;  // the G-buffer's depth (nearest)
uniform vec2 u_proj_z;      // the projection's [2][2] and [3][2]: window depth -> view distance
uniform float u_depth_jump; // relative change of view distance per step that ends a streamline
uniform int u_steps;
uniform float u_step;       // pixels
uniform float u_period;     // sawtooth period along the streamline, pixels
uniform float u_phase;      // in [0, 1): advances with time * speed / period
uniform float u_contrast;
uniform int u_max_families;

out vec4 o_lic;

const float TAU = 6.28318530718;

// The field frame at pixel position x; false off the surface or where there is no field
// (the G-buffer's background and field-less layers hold a zero frame).
bool frame_at(vec2 x, out vec2 a, out vec2 b) {
  ivec2 px = ivec2(floor(x));
  ivec2 size = textureSize(u_basis, 0);
  if (any(lessThan(px, ivec2(0))) || any(greaterThanEqual(px, size))) return false;
  vec4 e = texelFetch(u_basis, px, 0) * 2.0 - 1.0;
  a = e.xy;
  b = e.zw;
  return dot(a, a) + dot(b, b) > 0.01;  // the larger has length 1 where there is a field
}

vec2 safe_normalize(vec2 v) {
  float l = length(v);
  return l > 1e-6 ? v / l : vec2(0.0);
}

// The field direction (screen space, unit) nearest to `prev` among the n of this frame.
// N = 1, 2, 4 need no trigonometry (SwiftShader runs this per step and pixel).
vec2 nearest_direction(vec2 a, vec2 b, vec2 prev, float n) {
  if (n == 1.0) return safe_normalize(a);
  float det = a.x * b.y - a.y * b.x;
  if (abs(det) < 1e-3) return safe_normalize(dot(prev, a) >= 0.0 ? a : -a);  // seen edge-on
  vec2 c = vec2(b.y * prev.x - b.x * prev.y, a.x * prev.y - a.y * prev.x) / det;  // prev in (a, b)
  if (n == 2.0) return safe_normalize(c.x >= 0.0 ? a : -a);
  if (n == 4.0) return safe_normalize(abs(c.x) >= abs(c.y) ? (c.x >= 0.0 ? a : -a) : (c.y >= 0.0 ? b : -b));
  float k = floor(atan(c.y, c.x) * n / TAU + 0.5);
  float angle = TAU * k / n;
  return safe_normalize(cos(angle) * a + sin(angle) * b);
}

// Distance from the eye along the view axis at pixel px.
float view_distance(ivec2 px) {
  float ndc = 2.0 * texelFetch(u_depth, px, 0).r - 1.0;
  return u_proj_z.y / (ndc + u_proj_z.x);
}

float kernel(float arc, float half_length) {
  float hann = 0.5 + 0.5 * cos(3.14159265 * arc / half_length);
  return hann * (0.1 + fract(arc / u_period + u_phase));
}

// Adds the weighted noise along one half of the streamline (sgn = +1 downstream, -1 upstream).
void trace(vec2 x, vec2 dir, float n, float sgn, vec2 texel, float half_length, float sheet, inout float sum,
           inout float wsum) {
  vec2 prev = dir;
  float z = view_distance(ivec2(floor(x)));
  for (int i = 1; i <= u_steps; ++i) {
    vec2 a, b;
    if (!frame_at(x, a, b)) return;
    vec2 d = nearest_direction(a, b, prev, n);
    if (d == vec2(0.0)) return;
    x += sgn * u_step * d;
    prev = d;
    ivec2 px = ivec2(floor(x));
    if (any(lessThan(px, ivec2(0))) || any(greaterThanEqual(px, textureSize(u_noise, 0)))) return;
    if (abs(texelFetch(u_noise, px, 0).b - sheet) > 0.5 / 255.0) return;
    float z_next = view_distance(px);
    if (abs(z_next - z) > u_depth_jump * z) return;
    z = z_next;
    vec4 s = texture(u_noise, x * texel);
    if (s.a < 0.5) return;
    float w = kernel(sgn * float(i) * u_step, half_length);
    sum += w * s.r;
    wsum += w;
  }
}

void main() {
  vec2 x0 = gl_FragCoord.xy;
  vec2 a, b;
  if (!frame_at(x0, a, b)) {
    o_lic = vec4(0.5, 0.0, 0.0, 0.0);
    return;
  }
  vec4 here = texelFetch(u_noise, ivec2(x0), 0);
  float n = max(floor(here.g * 255.0 + 0.5), 1.0);
  int lines = int(n) % 2 == 0 ? int(n) / 2 : int(n);
  int shown = min(lines, u_max_families);
  vec2 texel = 1.0 / vec2(textureSize(u_noise, 0));
  float half_length = float(u_steps + 1) * u_step;
  float total = 0.0;
  for (int m = 0; m < shown; ++m) {
    float j = floor(float(m * lines) / float(shown));
    float angle = TAU * j / n;
    vec2 dir = safe_normalize(cos(angle) * a + sin(angle) * b);
    float w0 = kernel(0.0, half_length);
    float sum = w0 * here.r, wsum = w0;
    if (dir != vec2(0.0)) {
      trace(x0, dir, n, 1.0, texel, half_length, here.b, sum, wsum);
      trace(x0, dir, n, -1.0, texel, half_length, here.b, sum, wsum);
    }
    total += sum / wsum;
  }
  float mean = total / float(shown);
  // Averaging families lowers the contrast by about sqrt(families): give it back.
  float lic = 0.5 + u_contrast * sqrt(float(shown)) * (mean - 0.5);
  o_lic = vec4(clamp(lic, 0.0, 1.0), 0.0, 0.0, 1.0);
}
