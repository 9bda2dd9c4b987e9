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
varying float v_pickId;

void main() {
    vec4 eye = u_modelView * vec4(a_position, 1.0);
    v_eyePosition = eye.xyz;
    v_eyeNormal = (u_modelView * vec4(a_normal, 0.0)).xyz;
    v_fieldTexcoord = vec3(a_fieldPick.x, a_texcoord);
    v_pickId = a_fieldPick.y;
    gl_Position = u_projection * eye;
}
