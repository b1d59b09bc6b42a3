#version 330 core
// A cell of the 2D view: the reference image, tinted by the cell's colour, with a one-pixel
// outline in a darker shade so that neighbouring cells of one colour stay apart. Strength 0 gives
// the image's own texel, untouched (a screenshot at image size is the image).
//
// Why not a plain mix(image, colour, strength): its result is as much the photo as the colour, so
// one verdict reads brown on grass and salmon on a table, and neither is the legend's swatch. Here
// the tint is the swatch itself, lit by the photo's shading: the swatch's linear RGB times the
// photo's luminance relative to its neighbourhood (a coarse mip level, the local mean). Scaling
// linear RGB keeps the swatch's chromaticity, and the ratio is about 1 on average whatever the
// ground's own brightness or colour, so a cell reads as the legend's colour on grass and on a
// table alike, with the ground's texture still in it. From u_full_tint up the tint covers the
// image wholly and the texture fades until strength 1 is the flat swatch; below it the photo
// shows through (the operator asked for less tint).
//
// A selected cell keeps its tint and is framed v_frame window pixels wide in u_selected, with the
// darker outline just inside the frame, so that the verdict under a selection still reads; the
// frames are drawn again over the overlay of the selected cells' points and planes
// (u_frames_only).
in vec2 v_uv;
in vec2 v_local;
in vec4 v_color;
in float v_strength;
in float v_frame;

uniform sampler2D u_image;
uniform float u_full_tint;       // strength from which the tint covers the image (CellQuadPass.h)
uniform float u_shade_contrast;  // exponent on the photo's relative luminance at that strength
uniform float u_shade_lod;       // mip level whose texels are the neighbourhood's mean
uniform vec3 u_selected;         // the selection's frame (ColorMap.h's kSelectedColor)
uniform bool u_frames_only;      // only the frames, drawn again over the 2D overlay

out vec4 o_color;

vec3 toLinear(vec3 c) { return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(0.04045, c)); }
vec3 toSrgb(vec3 c) {
    c = clamp(c, 0.0, 1.0);
    return mix(c * 12.92, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}
float luminance(vec3 linear_rgb) { return dot(linear_rgb, vec3(0.2126, 0.7152, 0.0722)); }

void main() {
    vec3 image = texture(u_image, v_uv).rgb;
    vec3 around = textureLod(u_image, v_uv, u_shade_lod).rgb;
    // Distance to the cell's edge in window pixels, whatever the zoom.
    vec2 to_edge = min(v_local, 1.0 - v_local) / max(fwidth(v_local), vec2(1e-6));
    float edge = min(to_edge.x, to_edge.y);
    // A pixel the quad covers in part is shaded from its centre, outside the quad, where the
    // distance is negative: only a selected cell's frame is drawn there.
    if (v_frame > 0.0 && edge < v_frame) {
        o_color = vec4(u_selected, 1.0);
        return;
    }
    if (u_frames_only) discard;
    bool outline = edge - v_frame < 1.0;

    float coverage = clamp(v_strength / u_full_tint, 0.0, 1.0);
    float flatness = clamp((v_strength - u_full_tint) / max(1.0 - u_full_tint, 1e-6), 0.0, 1.0);
    float contrast = u_shade_contrast * (1.0 - flatness);
    // Floors keep black photo pixels from dividing by zero or darkening the swatch to nothing.
    float shade = pow(max(luminance(toLinear(image)), 1e-3) / max(luminance(toLinear(around)), 0.01), contrast);
    vec3 tint = toLinear(v_color.rgb) * (outline ? 0.3 : shade);
    o_color = vec4(mix(image, toSrgb(tint), coverage), 1.0);
}
