// 2-D overlay in pixels, origin at the top left.
#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec4 point_colour;
uniform vec2 viewport;
out vec4 colour;
void main() {
  colour = point_colour;
  gl_Position = vec4(2.0 * pixel.x / viewport.x - 1.0, 1.0 - 2.0 * pixel.y / viewport.y, 0.0, 1.0);
}
