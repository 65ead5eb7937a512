// Silhouette lines from the shading normal: where the surface turns away from the viewer
// (n.v -> 0) the colour darkens over about u_silhouette_width pixels. Cheap, one pass, and
// it works for every layer and pass; it marks contours of smooth surfaces (not creases).
uniform bool u_silhouette;
uniform float u_silhouette_width;  // framebuffer pixels

vec3 apply_silhouette(vec3 c, vec3 base, vec3 n, vec3 pos_view) {
  if (!u_silhouette) return c;
  float ndv = abs(dot(normalize(n), normalize(-pos_view)));
  float w = max(fwidth(ndv) * u_silhouette_width, 1e-4);
  float line = 1.0 - smoothstep(0.0, w, ndv);
  return mix(c, base * 0.25, line);
}
