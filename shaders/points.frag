#version 330 core
// Points of three pixels and more are drawn round; smaller ones stay square (a disc of two pixels
// would lose most of its area).
in vec4 v_color;

uniform float u_point_size;

out vec4 o_color;

void main() {
    if (u_point_size >= 3.0 && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
    o_color = vec4(v_color.rgb, 1.0);
}
