// Two-sided Lambert shading with a head light and ambient term; alpha from the instance colour.
#version 330 core
in vec3 view_normal;
in vec4 colour;
uniform float edge_darkening;
out vec4 fragment;
void main() {
  vec3 n = normalize(view_normal);
  float lambert = abs(n.z);
  fragment = vec4(colour.rgb * (0.35 + 0.65 * lambert) * (1.0 - edge_darkening), colour.a);
}
