// The picked face (web/render/pick_pass.h) drawn in a highlight colour, so a click shows what
// it hit.
uniform int u_highlight_face;  // -1: none on this layer
uniform vec3 u_highlight_colour;  // linear RGB

vec3 apply_highlight(vec3 c, int face) {
  return face == u_highlight_face ? mix(c, u_highlight_colour, 0.65) : c;
}
