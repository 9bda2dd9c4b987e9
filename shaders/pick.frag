#version 100
// Colour-ID pass for picking: the plate id + 1 as 24-bit RGB (0 = background). Its bytes come
// from the vertex stage (v_pickColor, k / 255 each), which mediump carries exactly enough to
// round back to k: the id itself would not survive a mediump fragment stage (Mali-400).
// Prepended: CLIP_PLANE, as strip.frag (what a cut-away hides cannot be picked).
// highp where there is one, so the cut falls where strip.frag puts it.
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

varying vec3 v_eyePosition;
varying vec3 v_pickColor;
#ifdef CLIP_PLANE
uniform vec4 u_clipPlane;
#endif

void main() {
#ifdef CLIP_PLANE
    if (dot(u_clipPlane.xyz, v_eyePosition) + u_clipPlane.w < 0.0) discard;
#endif
    gl_FragColor = vec4(v_pickColor, 1.0);
}
