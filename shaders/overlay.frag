#version 100
// The overlay's picture, or one flat colour where u_color.a > 0 (a marker line).
precision mediump float;

uniform sampler2D u_image;
uniform vec4 u_color;

varying vec2 v_texcoord;

void main() {
    gl_FragColor = u_color.a > 0.0 ? u_color : texture2D(u_image, v_texcoord);
}
