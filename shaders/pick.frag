#version 100
// Colour-ID pass for picking: the plate id + 1 as 24-bit RGB (0 = background).
precision highp float;

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec3 v_fieldTexcoord;
varying float v_pickId;

void main() {
    float id = floor(v_pickId + 0.5);
    float r = mod(id, 256.0);
    float g = mod(floor(id / 256.0), 256.0);
    float b = floor(id / 65536.0);
    gl_FragColor = vec4(r, g, b, 255.0) / 255.0;
}
