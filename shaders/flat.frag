// Unlit colour, for lines and the 2-D overlay.
#version 330 core
in vec4 colour;
out vec4 fragment;
void main() { fragment = colour; }
