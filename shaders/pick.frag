#version 100
// Colour-ID pass for picking: the plate id + 1 as 24-bit RGB (0 = background).
// Prepended: CLIP_PLANE, as strip.frag (what a cut-away hides cannot be picked).
precision highp float;

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec3 v_fieldTexcoord;
varying float v_pickId;
#ifdef CLIP_PLANE
uniform vec4 u_clipPlane;
#endif

void main() {
#ifdef CLIP_PLANE
    if (dot(u_clipPlane.xyz, v_eyePosition) + u_clipPlane.w < 0.0) discard;
#endif
    float id = floor(v_pickId + 0.5);
    float r = mod(id, 256.0);
    float g = mod(floor(id / 256.0), 256.0);
    float b = floor(id / 65536.0);
    gl_FragColor = vec4(r, g, b, 255.0) / 255.0;
}
