#version 330 core
// A cell's plane in 3D: its colour, darker along the outline so that the grid reads in depth.
in vec2 v_local;
in vec4 v_color;

out vec4 o_color;

void main() {
    vec2 to_edge = min(v_local, 1.0 - v_local) / max(fwidth(v_local), vec2(1e-6));
    float edge = min(to_edge.x, to_edge.y) < 1.0 ? 0.55 : 1.0;
    o_color = vec4(v_color.rgb * edge, 1.0);
}
