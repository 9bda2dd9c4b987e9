#version 100
precision mediump float;
uniform vec4 u_a[4];
varying float v_i;
void main() { gl_FragColor = u_a[int(v_i)]; }
