#version 100
precision mediump float;
uniform vec4 u_a[4];
varying float v_i;
void main() { float s = 0.0; int i = 0; while (i < 3) { s += 1.0; i++; } gl_FragColor = u_a[int(v_i)] * s; }
