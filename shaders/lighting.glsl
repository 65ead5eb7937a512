// Surface lighting in view space (camera at the origin), linear RGB.
// Two-sided Blinn-Phong lit by a headlight tilted slightly upwards (pure headlights flatten
// relief), plus a sky/ground hemisphere fill and a cool rim that separates silhouettes from
// the background. Back faces get a darker, warmer tint so the inside of an open or cut
// surface reads as "inside".
uniform vec3 u_up_view;  // the scene's up axis in view space (for the hemisphere light)

vec3 shade_surface(vec3 base, vec3 n, vec3 pos_view, bool front_facing) {
  vec3 v = normalize(-pos_view);
  if (!front_facing) {
    n = -n;
    base = mix(base, vec3(0.45, 0.32, 0.22), 0.45) * 0.8;
  }
  vec3 l = normalize(v + 0.45 * u_up_view);
  float diffuse = max(dot(n, l), 0.0);
  vec3 h = normalize(l + v);
  float specular = pow(max(dot(n, h), 0.0), 64.0) * 0.25;
  float hemi = 0.5 + 0.5 * dot(n, u_up_view);
  vec3 ambient = mix(vec3(0.16, 0.15, 0.14), vec3(0.36, 0.39, 0.45), hemi);
  float rim = pow(1.0 - max(dot(n, v), 0.0), 3.0) * 0.22;
  return base * (ambient + 0.75 * diffuse) + vec3(specular) + rim * vec3(0.55, 0.65, 0.80);
}

vec3 srgb_from_linear(vec3 c) { return pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)); }
