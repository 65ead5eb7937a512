#version 300 es
// Overlay fragments: lines flat; points as round glyphs with a dark rim (u_points = 1).
precision highp float;

in vec4 v_colour;
uniform int u_points;
out vec4 frag_colour;

void main() {
  vec4 c = v_colour;
  if (u_points == 1) {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    float r = dot(d, d);
    if (r > 1.0) discard;
    if (r > 0.62) c.rgb *= 0.15;  // rim: readable on any layer colour
  }
  frag_colour = vec4(pow(c.rgb, vec3(1.0 / 2.2)), c.a);
}
