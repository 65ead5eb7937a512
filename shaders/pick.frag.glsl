#version 300 es
// Picking: each fragment writes its face id + 1 (24 bits in RGB) and layer index + 1 (A)
// into an RGBA8 target; 0 means "nothing here".
precision highp float;
precision highp int;
uniform int u_layer;
flat in int v_face;
out vec4 o_id;
void main() {
  int id = v_face + 1;
  o_id = vec4(float(id & 255), float((id >> 8) & 255), float((id >> 16) & 255), float(u_layer + 1)) / 255.0;
}
