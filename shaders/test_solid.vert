// Test-only pair (tests/gl/test_gl_plumbing.cpp): clip-space 2D positions, one flat colour.
attribute vec2 a_position;

void main() {
    gl_Position = vec4(a_position, 0.0, 1.0);
}
