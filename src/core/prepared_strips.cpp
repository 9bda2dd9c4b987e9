#include "core/prepared_strips.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stripview {

double stripBoundRadius(const StripFrame<double>& f, const MeshExtent& e, const DeformOptions& k) {
    // A vertex = axis point + its offset in the cross-section (rotated, so no longer than
    // sectionRadius). The axis point: along the chord within L/2 of M (L (1/2 + a) where the
    // cubic runs on past the pins), plus the deflection |u| <= L (|du0| + |du1|) hermite;
    // rigid ends leave the pins (where u = 0) along a rigid end at most `overhang` long.
    const double L = f.chord.L, slopes = std::abs(f.du0) + std::abs(f.du1);
    const double a = e.overhang / e.l;
    const double along = k.rigidEnds ? L / 2 + e.overhang : L * (0.5 + a);
    return along + L * slopes * e.hermite + e.sectionRadius;
}

void prepareStrips(PreparedStrips& out, const std::vector<StripState>& states, const std::vector<uint32_t>& meshOfStrip,
                   const std::vector<uint8_t>& visible, const std::vector<MeshExtent>& extents, double zoom,
                   const DeformOptions& kinematics) {
    const size_t n = states.size();
    if (meshOfStrip.size() != n) throw std::invalid_argument("prepareStrips: meshOfStrip and states differ in size");
    if (!visible.empty() && visible.size() != n)
        throw std::invalid_argument("prepareStrips: visible and states differ in size");
    out.zoom = zoom;
    out.rigidEnds = kinematics.rigidEnds;
    out.frames.assign(n, StripFrame<double>{});
    out.radius.assign(n, 0.0);
    out.valid.assign(n, 0);
    for (size_t i = 0; i < n; ++i) {
        if (!visible.empty() && !visible[i]) continue;
        if (meshOfStrip[i] >= extents.size())
            throw std::invalid_argument("prepareStrips: strip " + std::to_string(i) + " names mesh " +
                                        std::to_string(meshOfStrip[i]) + " of " + std::to_string(extents.size()));
        const MeshExtent& e = extents[meshOfStrip[i]];
        out.frames[i] = prepareStrip(states[i], e.l, zoom);
        out.radius[i] = stripBoundRadius(out.frames[i], e, kinematics);
        out.valid[i] = 1;
    }
}

PreparedStrips prepareStrips(const std::vector<StripState>& states, const std::vector<uint32_t>& meshOfStrip,
                             const std::vector<uint8_t>& visible, const std::vector<MeshExtent>& extents,
                             double zoom, const DeformOptions& kinematics) {
    PreparedStrips p;
    prepareStrips(p, states, meshOfStrip, visible, extents, zoom, kinematics);
    return p;
}

PreparedStrips preparedStrip(const PreparedStrips& p, size_t i) { return preparedSubset(p, {i}); }

PreparedStrips preparedSubset(const PreparedStrips& p, const std::vector<size_t>& which) {
    PreparedStrips some;
    some.zoom = p.zoom;
    some.rigidEnds = p.rigidEnds;
    for (size_t i : which) {
        some.frames.push_back(p.frames.at(i));
        some.radius.push_back(p.radius.at(i));
        some.valid.push_back(p.valid.at(i));
    }
    return some;
}

}  // namespace stripview
