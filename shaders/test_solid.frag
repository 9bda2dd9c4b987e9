// Test-only pair: writes u_color unchanged (highp where the driver has it, so float targets
// read back the exact uniform values).
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

uniform vec4 u_color;

void main() {
    gl_FragColor = u_color;
}
