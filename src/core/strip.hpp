// Strip kinematics of spec/strip-kinematics.md (docs/strip-kinematics.md in this repo).
//
// How to use:
//   StripState s = ...;                         // per plate, per frame, from the simulation
//   StripFrame<double> f = prepareStrip(s, l, zoom);   // once per strip: zoom + chord frame
//   DeformOptions o;                            // exact/simplified, rigid ends, normal mode
//   glm::dvec3 R = deformPosition(f, l, r, o);  // per vertex
//   DeformedVertex<double> v = deformVertex(f, l, r, n, o);  // position, normal, field
//
// `prepareStrip` is the CPU half of the split that the vertex shader relies on: what it
// returns is exactly what the renderer packs into uniforms, so the CPU reference and the
// shader start from the same numbers. Everything here is plain arithmetic over GLM.
#pragma once

#include <glm/glm.hpp>

namespace stripview {

// The deformed state of one strip (spec section 2), always held in double: positions are
// large and deformations tiny, so the state is never stored in float.
struct StripState {
    glm::dvec3 A{-0.5, 0.0, 0.0};  // deformed position of A0 (p = 0)
    glm::dvec3 B{0.5, 0.0, 0.0};   // deformed position of A1 (p = 1)
    double phi0 = 0, phi1 = 0;     // twist angles at p = 0, 1
    double du0 = 0, du1 = 0;       // bending slopes at p = 0, 1
    double f0 = 0, g0 = 0;         // field value and p-derivative at p = 0
    double f1 = 0, g1 = 0;         // field value and p-derivative at p = 1
};

// The undeformed strip of middle length l: every vertex maps to itself.
StripState restState(double l);

// False when any number of the state is NaN or Inf.
bool isFinite(const StripState& s);

enum class KinematicsMode { Exact, Simplified };  // simplified drops c_nu (spec section 8)
enum class NormalMode { Exact, Rotated };         // deformation gradient vs. P n (section 11)

struct DeformOptions {
    KinematicsMode mode = KinematicsMode::Exact;
    bool rigidEnds = true;
    NormalMode normal = NormalMode::Exact;
};

// Deformation zoom K (spec section 9), in double. K = 1 returns the state unchanged, K = 0
// the rigidly placed rest shape. Limits that keep every K finite (docs/choices.md, "Zoom limits"):
// K is clamped to 1e6, the zoomed slopes to +-1e6 and the zoomed chord length at 0 (a strip cannot pass through itself) and the
// chord direction is that of the unzoomed state, so it survives L_K = 0.
StripState zoomState(const StripState& s, double l, double zoom);

// Chord frame (spec section 3): L, tau, nu, n. Degenerate cases get a defined frame:
// L = 0 takes tau = i, tau parallel to k takes nu = j.
template <class T>
struct ChordFrame {
    T L;
    glm::vec<3, T> tau, nu, n;
};
ChordFrame<double> chordFrame(const glm::dvec3& A, const glm::dvec3& B);

// Everything per strip the per-vertex evaluation needs (spec section 12, step 2 done once):
// the zoomed state reduced to its chord frame plus twist, slopes and field.
template <class T>
struct StripFrame {
    glm::vec<3, T> M;   // chord midpoint (A + B) / 2: the rigid part of the placement
    ChordFrame<T> chord;
    T phi0, dphi;       // twist at p = 0 and its change over the middle part (phi1 - phi0)
    T du0, du1;
    T f0, g0, f1, g1;
};

// Zoom then chord frame. The chord direction comes from the unzoomed state (see zoomState).
StripFrame<double> prepareStrip(const StripState& s, double l, double zoom = 1.0);
// prepareStrip calls made on the calling thread so far: for the tests that a picture prepares
// each strip once per layer (core/prepared_strips.hpp; a thread's own count, nothing shared).
unsigned long long prepareStripCalls();
StripFrame<float> toFloat(const StripFrame<double>& f);

// The cross-section at axial coordinate p: axis point, rotation P = [tau nu_f n_f] Q
// (columns are the images of i, j, k), unit axis tangent T = P i, and the field.
template <class T>
struct CrossSection {
    glm::vec<3, T> R0;
    glm::mat<3, 3, T> P;
    T field;
};

// Axial coordinate of an undeformed point (spec section 1).
template <class T>
T axialCoordinate(T x, T l) { return x / l + T(0.5); }

template <class T>
CrossSection<T> crossSection(const StripFrame<T>& f, T p, KinematicsMode mode);

template <class T>
struct DeformedVertex {
    glm::vec<3, T> position;
    glm::vec<3, T> normal;  // unit length
    T field;
};

template <class T>
glm::vec<3, T> deformPosition(const StripFrame<T>& f, T l, const glm::vec<3, T>& r,
                              const DeformOptions& o);

// Position, normal (o.normal decides which) and field of one undeformed vertex r with
// unit normal n.
template <class T>
DeformedVertex<T> deformVertex(const StripFrame<T>& f, T l, const glm::vec<3, T>& r,
                               const glm::vec<3, T>& n, const DeformOptions& o);

// Deformation gradient F = dR/dr (spec section 11): columns dR/dx, dR/dy, dR/dz.
template <class T>
glm::mat<3, 3, T> deformationGradient(const StripFrame<T>& f, T l, const glm::vec<3, T>& r,
                                      const DeformOptions& o);

}  // namespace stripview
