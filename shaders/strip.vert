#version 100
// The strip vertex shader (docs/strip-kinematics.md sections 1-12), GLSL ES 1.00 for
// OpenGL ES 2 and WebGL 1. It mirrors src/core/strip.cpp line for line; the GPU/CPU parity
// test compares the two through readback.
//
// Prepended at run time by the renderer (after #version):
//   STRIPS_PER_BATCH      size of the strip uniform array, from GL_MAX_VERTEX_UNIFORM_VECTORS
//   STRIP_SIMPLIFIED      drop c_nu (spec section 8)
//   STRIP_NO_RIGID_ENDS   the ends follow the cubic (p unclamped)
//   STRIP_ROTATED_NORMAL  the paper's P n instead of the exact cofactor normal
//   STRIP_PARITY          tests only: each vertex is one point at a_parityPixel
//
// Uniform-array layout: each strip takes 4 vec4 rows of u_strips, at 4 * slot:
//   row 0: M.xyz (chord midpoint, relative to the scene origin), L (zoomed chord length)
//   row 1: tau.xyz (unit chord direction), phi0 (twist at p = 0, in [-pi, pi])
//   row 2: dphi = phi1 - phi0, du0, du1, plate id + 1 (0: none; for picking)
//   row 3: f0, g0, f1, g1 (Hermite field)
// nu and n are rebuilt from tau (spec section 3), so the layout needs no fifth row.
// Zoom (spec section 9) is applied on the CPU in double while packing.

precision highp float;

attribute vec3 a_position;  // undeformed, object frame: axis x, middle part -l/2..l/2
attribute vec3 a_normal;
attribute vec2 a_texcoord;
attribute float a_slot;     // strip slot inside the batch (per vertex or per instance)
#ifdef STRIP_PARITY
attribute vec2 a_parityPixel;
#endif

uniform mat4 u_modelView;
uniform mat4 u_projection;
uniform vec4 u_mesh;        // x: l, the middle length of the mesh
uniform vec4 u_strips[STRIPS_PER_BATCH * 4];

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;   // not normalised: the fragment stage normalises after interpolation
varying vec3 v_fieldTexcoord;  // x: field value, yz: texture coordinates
varying float v_pickId;    // the id itself (parity tests)
varying vec3 v_pickColor;  // its bytes (pick.frag)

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
    int row = int(a_slot + 0.5) * 4;
    vec4 s0 = u_strips[row];
    vec4 s1 = u_strips[row + 1];
    vec4 s2 = u_strips[row + 2];
    vec4 s3 = u_strips[row + 3];
    vec3 M = s0.xyz;
    float L = s0.w;
    vec3 tau = s1.xyz;
    float dphi = s2.x, du0 = s2.y, du1 = s2.z;
    float l = u_mesh.x;

    // Chord frame (section 3); tau parallel to k takes nu = j.
    float planar = length(tau.xy);
    vec3 nu = planar > 1e-6 ? vec3(-tau.y, tau.x, 0.0) / planar : vec3(0.0, 1.0, 0.0);
    vec3 n = cross(tau, nu);

    // Step 1: clamping x, not p, keeps the rest state exact (d.x = 0 in the middle).
    float x = a_position.x;
#ifdef STRIP_NO_RIGID_ENDS
    float xc = x;
#else
    float xc = clamp(x, -0.5 * l, 0.5 * l);
#endif
    float pc = xc / l + 0.5;
    vec3 d = vec3(x - xc, a_position.yz);

    // Step 3: twist (section 4).
    float phi = s1.w + pc * dphi;
    float cphi = cos(phi), sphi = sin(phi);
    vec3 nuf = cphi * nu + sphi * n;
    vec3 nf = cphi * n - sphi * nu;

    // Step 4: Hermite values (sections 5, 10).
    float p2 = pc * pc, p3 = p2 * pc;
    float H0 = 1.0 - 3.0 * p2 + 2.0 * p3;
    float H1 = pc - 2.0 * p2 + p3;
    float H2 = 3.0 * p2 - 2.0 * p3;
    float H3 = p3 - p2;
    float dH1 = 1.0 - 4.0 * pc + 3.0 * p2;
    float dH3 = 3.0 * p2 - 2.0 * pc;
    float h = du0 * H1 + du1 * H3;   // u / L
    float u = L * h;
    float b = du0 * dH1 + du1 * dH3; // c_n = u'
#ifdef STRIP_SIMPLIFIED
    float a = 0.0;
#else
    float a = -h * dphi;             // c_nu = -u phi', without dividing by L
#endif

    // Step 5: bending rotation Q in closed form: the minimal rotation taking i to
    // (1, a, b) / s. No trigonometry: cos(atan w) = 1/s, sin(atan w) = w/s.
    float s = sqrt(1.0 + a * a + b * b);
    float invS = 1.0 / s;
    float k = invS / (s + 1.0);
    float m = a * d.y + b * d.z;
    vec3 q = vec3((d.x - m) * invS, a * d.x * invS + d.y - a * k * m, b * d.x * invS + d.z - b * k * m);

    // Step 6: position (section 7).
    vec3 R = M + (xc * (L / l) + q.x) * tau + (u + q.z) * nf + q.y * nuf;

    // Step 7: normal (section 11). Columns of P = [tau nu_f n_f] Q.
    vec3 P0 = (tau + a * nuf + b * nf) * invS;
    vec3 P1 = -a * invS * tau + (1.0 + b * b + s) * k * nuf - a * b * k * nf;
    vec3 P2 = -b * invS * tau - a * b * k * nuf + (1.0 + a * a + s) * k * nf;
#ifdef STRIP_ROTATED_NORMAL
    vec3 N = a_normal.x * P0 + a_normal.y * P1 + a_normal.z * P2;
#else
    // dR/dx: T in a rigid end; (1/l) dR/dp in the middle, dR/dp differentiated analytically
    // (there d.x = 0). Then cofactor(F) n = n.x (P1 x P2) + n.y (P2 x c1) + n.z (c1 x P1),
    // with P1 x P2 = P0.
    vec3 c1 = P0;
    if (x == xc) {
        float db = du0 * (6.0 * pc - 4.0) + du1 * (6.0 * pc - 2.0);
#ifdef STRIP_SIMPLIFIED
        float da = 0.0;
#else
        float da = -b * dphi;
#endif
        float ds = (a * da + b * db) * invS;
        float dk = -k * k * (2.0 * s + 1.0) * ds;
        float dm = da * d.y + db * d.z;
        vec3 dq = vec3(-dm * invS + m * ds * invS * invS,
                       -(da * k * m + a * dk * m + a * k * dm),
                       -(db * k * m + b * dk * m + b * k * dm));
        vec3 dRdp = (L + dq.x) * tau + (L * b + dq.z + dphi * q.y) * nf +
                    (dq.y - u * dphi - dphi * q.z) * nuf;
        c1 = dRdp / l;
    }
    vec3 N = a_normal.x * P0 + a_normal.y * cross(P2, c1) + a_normal.z * cross(c1, P1);
#endif

    float field = s3.x * H0 + s3.y * H1 + s3.z * H2 + s3.w * H3;

    vec4 eye = u_modelView * vec4(R, 1.0);
    v_eyePosition = eye.xyz;
    v_eyeNormal = (u_modelView * vec4(N, 0.0)).xyz;
    v_fieldTexcoord = vec3(field, a_texcoord);
    v_pickId = s2.w;
    v_pickColor = pickColor(v_pickId);
#ifdef STRIP_PARITY
    gl_Position = vec4(a_parityPixel, 0.0, 1.0);
    gl_PointSize = 1.0;
#else
    gl_Position = u_projection * eye;
#endif
}
