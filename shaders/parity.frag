#version 100
// Tests only: writes one output of strip.vert (compiled with STRIP_PARITY) into a float
// render target, so the GPU's per-vertex results can be read back and compared with the
// C++ core. Prepended: PARITY_NORMAL or PARITY_FIELD (default: the position).
//
// Driver note (Mesa 22.3 llvmpipe): gl_FragColor is mediump in GLSL ES 1.00, and Mesa keeps
// it 32-bit only when it is written unconditionally; a write selected by a uniform branch
// came back rounded to 16-bit floats. So the output is chosen at compile time, not by an if.
// The comparison needs highp; mediump where there is none keeps the shader valid there.
#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;
#endif

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec3 v_fieldTexcoord;
varying float v_pickId;

void main() {
#if defined(PARITY_NORMAL)
    gl_FragColor = vec4(v_eyeNormal, 1.0);
#elif defined(PARITY_FIELD)
    gl_FragColor = vec4(v_fieldTexcoord.x, v_pickId, 0.0, 1.0);
#else
    gl_FragColor = vec4(v_eyePosition, 1.0);
#endif
}
