// The shadow pass: depth only.
#version 330 core
void main() {}
