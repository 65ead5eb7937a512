// Barycentric wireframe: lines of constant width in pixels along triangle edges, antialiased
// with screen-space derivatives (no geometry shader in WebGL2, no GL_LINES width control).
uniform bool u_wireframe;
uniform float u_wire_width;   // framebuffer pixels
uniform vec3 u_wire_colour;   // linear RGB

// 1 on an edge, 0 inside the triangle.
float wire_coverage(vec3 bary) {
  vec3 d = fwidth(bary);
  vec3 a = smoothstep(d * max(u_wire_width - 1.0, 0.0), d * (u_wire_width + 0.5), bary);
  return 1.0 - min(min(a.x, a.y), a.z);
}

vec3 apply_wireframe(vec3 c, vec3 bary) {
  return u_wireframe ? mix(c, u_wire_colour, wire_coverage(bary)) : c;
}
