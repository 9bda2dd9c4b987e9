#version 100
// The overlay's picture, or one flat colour where u_color.a > 0 (a marker line).
// highp where there is one: the viewer's 2x2 downsampling (presentTarget) samples a texture
// 2560 texels wide at texel corners, beyond mediump's 10-bit mantissa.
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

uniform sampler2D u_image;
uniform vec4 u_color;

varying vec2 v_texcoord;

void main() {
    gl_FragColor = u_color.a > 0.0 ? u_color : texture2D(u_image, v_texcoord);
}
