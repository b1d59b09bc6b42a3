#version 330 core
// One vertex of a cell quad: in window pixels for the 2D view, in metres (camera frame) for a
// plane of the 3D view; u_mvp takes either to clip space.
layout(location = 0) in vec3 a_position;
layout(location = 1) in vec2 a_uv;        // texture coordinate of the reference image (2D)
layout(location = 2) in vec2 a_local;     // 0..1 across the cell, for its outline
layout(location = 3) in vec4 a_color;     // the colour mode's colour (3D: or the selection's)
layout(location = 4) in float a_strength; // how much of a_color covers the image (2D)
layout(location = 5) in uint a_id;        // row-major cell index + 1 (0: no cell)
layout(location = 6) in float a_frame;    // 2D: the selection's frame, window pixels (0: none)

uniform mat4 u_mvp;

out vec2 v_uv;
out vec2 v_local;
out vec4 v_color;
out float v_strength;
out float v_frame;
flat out uint v_id;

void main() {
    gl_Position = u_mvp * vec4(a_position, 1.0);
    v_uv = a_uv;
    v_local = a_local;
    v_color = a_color;
    v_strength = a_strength;
    v_frame = a_frame;
    v_id = a_id;
}
