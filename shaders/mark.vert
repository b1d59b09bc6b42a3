#version 330 core
// One corner of a flat coloured square (a blocking map cell of the nearest miss): window pixels
// in 2D, metres (camera frame) in 3D, as u_mvp expects.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec4 a_color;

uniform mat4 u_mvp;

out vec4 v_color;

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
    v_color = a_color;
}
