#version 100
// A picture drawn flat over the view (render/image_overlay.hpp): a unit square placed by
// u_rect (x0, y0, x1, y1 in clip space), texture rows top-down.
precision highp float;

attribute vec2 a_corner;  // (0, 0) .. (1, 1)

uniform vec4 u_rect;

varying vec2 v_texcoord;

void main() {
    v_texcoord = vec2(a_corner.x, 1.0 - a_corner.y);
    gl_Position = vec4(mix(u_rect.xy, u_rect.zw, a_corner), 0.0, 1.0);
}
