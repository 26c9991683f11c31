// Instanced flat-shaded meshes: per-vertex position and normal, per-instance pose (4 vec4 columns) and colour; the
// position in the shadow map's light space too.
#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in mat4 instance_pose;
layout(location = 6) in vec4 instance_colour;
uniform mat4 view_projection;
uniform mat4 view;
uniform mat4 light_view_projection;
out vec3 view_normal;
out vec4 colour;
out vec4 light_position;
void main() {
  vec4 world = instance_pose * vec4(position, 1.0);
  // poses are rigid or uniformly scaled, so the pose's 3x3 part maps normals correctly up to length
  view_normal = mat3(view) * mat3(instance_pose) * normal;
  colour = instance_colour;
  light_position = light_view_projection * world;
  gl_Position = view_projection * world;
}
