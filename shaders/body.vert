#version 100
// Rigid bodies (rocker pins, pulley sheaves, meshes): each vertex of the undeformed mesh
// turned by its body's unit quaternion and moved by its position, GLSL ES 1.00. The same
// outputs as strip.vert, so strip.frag and pick.frag shade it; the parity test compares it
// with the C++ placement (render/body_renderer.hpp: placeBodyVertex) through readback.
//
// Prepended at run time by the renderer (after #version):
//   BODIES_PER_BATCH  size of the body uniform array, from GL_MAX_VERTEX_UNIFORM_VECTORS
//   BODY_PARITY       tests only: each vertex is one point at a_parityPixel
//
// Uniform-array layout: each body takes 3 vec4 rows of u_bodies, at 3 * slot:
//   row 0: position.xyz (relative to the scene origin), field value
//   row 1: orientation quaternion x, y, z, w (unit)
//   row 2: body id + 1 (0: none; for picking), 0, 0, 0

precision highp float;

attribute vec3 a_position;  // object frame
attribute vec3 a_normal;
attribute float a_slot;     // body slot inside the batch (per vertex or per instance)
#ifdef BODY_PARITY
attribute vec2 a_parityPixel;
#endif

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform vec4 u_bodies[BODIES_PER_BATCH * 3];

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec3 v_fieldTexcoord;
varying float v_pickId;    // the id itself (parity tests)
varying vec3 v_pickColor;  // its bytes (pick.frag)

// q v q*, in the form with two cross products.
vec3 rotate(vec4 q, vec3 v) {
    vec3 t = 2.0 * cross(q.xyz, v);
    return v + q.w * t + cross(q.xyz, t);
}

// The pick id (index + 1, below 2^24) as its three bytes over 255, for pick.frag: computed
// here, where highp holds it exactly; a GLES2 fragment stage may have only mediump, whose
// floats hold integers exactly only up to 2048.
vec3 pickColor(float id) {
    float n = floor(id + 0.5);
    float high = floor(n / 65536.0);
    float middle = floor((n - high * 65536.0) / 256.0);
    float low = n - high * 65536.0 - middle * 256.0;
    return vec3(low, middle, high) / 255.0;
}

void main() {
    int row = int(a_slot + 0.5) * 3;
    vec4 b0 = u_bodies[row];
    vec4 q = u_bodies[row + 1];
    vec3 R = b0.xyz + rotate(q, a_position);
    vec3 N = rotate(q, a_normal);

    vec4 eye = u_modelView * vec4(R, 1.0);
    v_eyePosition = eye.xyz;
    v_eyeNormal = (u_modelView * vec4(N, 0.0)).xyz;
    v_fieldTexcoord = vec3(b0.w, 0.0, 0.0);
    v_pickId = u_bodies[row + 2].x;
    v_pickColor = pickColor(v_pickId);
#ifdef BODY_PARITY
    gl_Position = vec4(a_parityPixel, 0.0, 1.0);
    gl_PointSize = 1.0;
#else
    gl_Position = u_projection * eye;
#endif
}
