#version 330 core
// A point of the cloud in its own colour.
layout(location = 0) in vec3 a_position;  // metres, camera frame
layout(location = 1) in vec4 a_color;     // normalised unsigned bytes
layout(location = 2) in uint a_id;        // its cell's index + 1, for picking

uniform mat4 u_mvp;
uniform float u_point_size;

out vec4 v_color;
flat out uint v_id;

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
    gl_PointSize = u_point_size;
    v_color = a_color;
    v_id = a_id;
}
