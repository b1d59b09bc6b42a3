#version 330 core
// A ring's ribbon: its colour, alpha for blending (the outline and the faint pass through the cloud).
in vec4 v_color;

out vec4 o_color;

void main() {
    o_color = v_color;
}
