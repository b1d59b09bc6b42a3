#version 330 core
// A textured rectangle in window pixels (the colour bar).
layout(location = 0) in vec2 a_position;
layout(location = 1) in vec2 a_uv;

uniform mat4 u_mvp;

out vec2 v_uv;

void main() {
    gl_Position = u_mvp * vec4(a_position, 0.0, 1.0);
    v_uv = a_uv;
}
