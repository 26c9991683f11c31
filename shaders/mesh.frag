// Two-sided Lambert shading with a head light and ambient term; alpha from the instance colour. Compiled with
// SHADOWS for batches that receive shadows: darkened where the overhead light's shadow map says something lies
// above (soft: four filtered lookups on a small circle).
#version 330 core
in vec3 view_normal;
in vec4 colour;
in vec4 light_position;
uniform float edge_darkening;
uniform float lit;              // 1: shaded by the head light; 0: the ground, its colour as it is
out vec4 fragment;

#ifdef SHADOWS
uniform float shadow_strength;  // how dark a full shadow is
uniform float shadow_radius;    // the soft edge's radius, in shadow-map texture coordinates
uniform sampler2DShadow shadow_map;

const vec2 kDisc[4] = vec2[](vec2(-0.94, -0.34), vec2(0.34, -0.94), vec2(0.94, 0.34), vec2(-0.34, 0.94));

float shadow() {
  vec3 p = light_position.xyz / light_position.w * 0.5 + 0.5;
  if (p.x < 0.0 || p.x > 1.0 || p.y < 0.0 || p.y > 1.0 || p.z > 1.0) return 1.0;
  // the map spans as much depth as width, so a surface at 56 degrees to the light changes depth by 1.5 disc radii
  // across the disc: a bias of that much keeps lit surfaces from shadowing themselves
  float bias = 0.002 + 1.5 * shadow_radius, seen = 0.0;
  for (int i = 0; i < 4; ++i) seen += texture(shadow_map, vec3(p.xy + kDisc[i] * shadow_radius, p.z - bias));
  return 1.0 - shadow_strength * (1.0 - seen / 4.0);
}
#else
float shadow() { return 1.0; }
#endif

void main() {
  vec3 n = normalize(view_normal);
  float shade = mix(1.0, 0.35 + 0.65 * abs(n.z), lit);
  fragment = vec4(colour.rgb * shade * shadow() * (1.0 - edge_darkening), colour.a);
}
