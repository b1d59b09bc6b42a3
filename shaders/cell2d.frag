#version 330 core
// A cell of the 2D view: the reference image, tinted by the cell's colour, with a one-pixel
// outline in a stronger tint so that neighbouring cells of one colour stay apart. Strength 0
// gives the image's own texel, untouched (a screenshot at image size is the image).
in vec2 v_uv;
in vec2 v_local;
in vec4 v_color;
in float v_strength;

uniform sampler2D u_image;

out vec4 o_color;

void main() {
    vec3 image = texture(u_image, v_uv).rgb;
    // Distance to the cell's edge in window pixels, whatever the zoom.
    vec2 to_edge = min(v_local, 1.0 - v_local) / max(fwidth(v_local), vec2(1e-6));
    bool outline = min(to_edge.x, to_edge.y) < 1.0;
    float strength = outline ? min(1.0, v_strength * 1.8) : v_strength;
    o_color = vec4(mix(image, v_color.rgb, strength), 1.0);
}
