#version 100
// Lit strip surface: Blinn-Phong, two-sided, light in eye space; optional field colour map
// (a 256 x 1 texture, range set by the caller); translucent when u_color.a < 1.
//
// Prepended at run time: FIELD_COLORS (colour by v_fieldTexcoord.x through u_colorMap);
// CLIP_PLANE (a cut-away: fragments on the negative side of u_clipPlane, in eye space, are
// dropped; the rigid renderer cuts pulleys in half with it).

#ifdef GL_FRAGMENT_PRECISION_HIGH
precision highp float;
#else
precision mediump float;   // some GLES2 GPUs (Mali-400) have no highp in the fragment stage
#endif

uniform vec4 u_color;        // base colour and opacity
uniform vec3 u_lightDir;     // unit, towards the light, eye space
uniform vec4 u_material;     // x: ambient, y: diffuse, z: specular, w: shininess
#ifdef FIELD_COLORS
uniform sampler2D u_colorMap;
uniform vec2 u_fieldRange;   // x: value at the map's start, y: 1 / (max - min)
#endif

varying vec3 v_eyePosition;
varying vec3 v_eyeNormal;
varying vec3 v_fieldTexcoord;
varying float v_pickId;
#ifdef CLIP_PLANE
uniform vec4 u_clipPlane;    // xyz: unit normal, w: offset; kept where dot(n, p) + w >= 0
#endif

void main() {
#ifdef CLIP_PLANE
    if (dot(u_clipPlane.xyz, v_eyePosition) + u_clipPlane.w < 0.0) discard;
#endif
    vec3 N = normalize(v_eyeNormal);
    if (!gl_FrontFacing) N = -N;   // two-sided: back faces of thin plates and cut views
    vec3 V = normalize(-v_eyePosition);
    vec3 H = normalize(u_lightDir + V);
    float diffuse = max(dot(N, u_lightDir), 0.0);
    float specular = diffuse > 0.0 ? pow(max(dot(N, H), 0.0), u_material.w) : 0.0;
    vec3 base = u_color.rgb;
#ifdef FIELD_COLORS
    float t = clamp((v_fieldTexcoord.x - u_fieldRange.x) * u_fieldRange.y, 0.0, 1.0);
    base = texture2D(u_colorMap, vec2(t * (255.0 / 256.0) + 0.5 / 256.0, 0.5)).rgb;
#endif
    vec3 color = base * (u_material.x + u_material.y * diffuse) + vec3(u_material.z * specular);
    gl_FragColor = vec4(color, u_color.a);
}
