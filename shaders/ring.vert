#version 330 core
// One corner of a segment of a polyline (a top pick's ring) drawn as a ribbon of constant width
// in window pixels, whatever the distance: GL 3.3 core promises no lines wider than one pixel.
// Every vertex of a segment carries both its ends; a_corner says which end and which side.
// Each ribbon runs half its width past both ends, so that the joints of a ring have no gaps.
layout(location = 0) in vec3 a_from;    // window pixels (2D) or metres (3D), as u_mvp expects
layout(location = 1) in vec3 a_to;
layout(location = 2) in vec2 a_corner;  // x: 0 at a_from, 1 at a_to; y: -1 or +1, the side
layout(location = 3) in vec4 a_color;

uniform mat4 u_mvp;
uniform vec2 u_viewport;     // pixels
uniform float u_half_width;  // pixels

out vec4 v_color;

void main() {
    vec4 from = u_mvp * vec4(a_from, 1.0);
    vec4 to = u_mvp * vec4(a_to, 1.0);
    v_color = a_color;
    if (from.w <= 0.0 || to.w <= 0.0) {  // behind the eye: every corner the same, nothing drawn
        gl_Position = vec4(0.0, 0.0, 0.0, 1.0);
        return;
    }
    vec2 half_viewport = 0.5 * u_viewport;
    vec2 along = to.xy / to.w * half_viewport - from.xy / from.w * half_viewport;
    float len = length(along);
    vec2 dir = len > 1e-6 ? along / len : vec2(1.0, 0.0);
    vec2 normal = vec2(-dir.y, dir.x);
    vec4 position = mix(from, to, a_corner.x);  // clip space is linear along the segment
    vec2 offset = (normal * a_corner.y + dir * (2.0 * a_corner.x - 1.0)) * u_half_width;
    position.xy += offset / half_viewport * position.w;
    gl_Position = position;
}
