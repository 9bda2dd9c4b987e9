#version 100
// The baseline without the paper: vertices already deformed on the CPU (src/core), drawn
// as they are. Same outputs as strip.vert, so the same fragment shaders apply.
precision highp float;

attribute vec3 a_position;   // deformed, relative to the scene origin
attribute vec3 a_normal;     // deformed
attribute vec2 a_fieldPick;  // x: field value, y: plate id + 1
attribute vec2 a_texcoord;

uniform mat4 u_modelView;
uniform mat4 u_projection;

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec3 v_fieldTexcoord;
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
    vec4 eye = u_modelView * vec4(a_position, 1.0);
    v_eyePosition = eye.xyz;
    v_eyeNormal = (u_modelView * vec4(a_normal, 0.0)).xyz;
    v_fieldTexcoord = vec3(a_fieldPick.x, a_texcoord);
    v_pickId = a_fieldPick.y;
    v_pickColor = pickColor(v_pickId);
    gl_Position = u_projection * eye;
}
