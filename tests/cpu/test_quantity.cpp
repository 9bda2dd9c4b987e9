// The kinematic quantities (core/quantity.hpp) against the kinematics they describe: the
// curvature and slope are checked by finite differences of the deformed axis that the core's
// deformPosition computes, the peaks and ranges by dense sampling.
#include <gtest/gtest.h>

#include <cmath>

#include "core/quantity.hpp"
#include "core/strip.hpp"
#include "support/random_states.hpp"

using namespace stripview;
using stripview::test::StateGenerator;

namespace {

// The deflection u at axial coordinate p of a state with no twist: the deformed axis point's
// offset from the chord, along the chord frame's n (spec section 5), with rigid ends off so
// that every p in [0, 1] is in the middle part.
double deflection(const StripState& s, double l, double p) {
    const StripFrame<double> f = prepareStrip(s, l);
    DeformOptions o;
    o.rigidEnds = false;
    const glm::dvec3 R = deformPosition(f, l, glm::dvec3((p - 0.5) * l, 0, 0), o);
    return glm::dot(R - s.A, f.chord.n);
}

StripState bentState(StateGenerator& g, double l) {
    StripState s = g.state(l);
    s.phi0 = s.phi1 = 0;  // the deflection is then along the chord frame's n
    s.du0 = g.uniform(-2e-3, 2e-3);
    s.du1 = g.uniform(-2e-3, 2e-3);
    return s;
}

}  // namespace

TEST(Quantity, NamesRoundTripAndFieldIsNotOne) {
    size_t n = 0;
    const QuantityInfo* all = kinematicQuantities(n);
    ASSERT_EQ(n, 5u);
    for (size_t i = 0; i < n; ++i) {
        Quantity q = Quantity::Field;
        ASSERT_TRUE(quantityFromName(all[i].name, q)) << all[i].name;
        EXPECT_EQ(q, all[i].quantity);
        EXPECT_STREQ(quantityInfo(q).name, all[i].name);
    }
    Quantity q;
    EXPECT_FALSE(quantityFromName("field", q));
    EXPECT_FALSE(quantityFromName("Strain", q));
    EXPECT_FALSE(quantityFromName("", q));
    EXPECT_STREQ(quantityInfo(Quantity::Curvature).unit, "1/m");
}

TEST(Quantity, StrainAndTwistOfAKnownState) {
    const double l = 0.0087;
    StripState s = restState(l);
    s.B.x += 2e-6;  // L = l + 2 um
    s.phi0 = 1e-3;
    s.phi1 = 4e-3;
    EXPECT_NEAR(plateValue(quantityHermite(s, l, Quantity::Strain)), 2e-6 / l, 1e-12);
    EXPECT_NEAR(plateValue(quantityHermite(s, l, Quantity::Twist)), 3e-3, 1e-15);
    EXPECT_NEAR(plateValue(quantityHermite(s, l, Quantity::TwistRate)), 3e-3 / l, 1e-12);
    // Constant along the plate.
    const HermiteValues h = quantityHermite(s, l, Quantity::Strain);
    EXPECT_DOUBLE_EQ(hermiteAt(h, 0.3), hermiteAt(h, 0.9));
}

TEST(Quantity, CurvatureAndSlopeAreTheDerivativesOfTheDeformedAxis) {
    StateGenerator g(11);
    double worstK = 0, worstS = 0;
    for (int i = 0; i < 200; ++i) {
        const double l = g.length();
        const StripState s = bentState(g, l);
        const double L = glm::length(s.B - s.A);
        const HermiteValues k = quantityHermite(s, l, Quantity::Curvature);
        const HermiteValues du = quantityHermite(s, l, Quantity::Slope);
        const double h = 1e-3;
        for (double p : {0.05, 0.3, 0.5, 0.71, 0.95}) {
            const double um = deflection(s, l, p - h), u0 = deflection(s, l, p), up = deflection(s, l, p + h);
            const double curvature = (up - 2 * u0 + um) / (h * h * L * L);  // d2u/ds2, s = L p
            const double slope = (up - um) / (2 * h * L);
            const double scaleK = (std::abs(s.du0) + std::abs(s.du1)) / L + 1e-9;
            const double scaleS = std::abs(s.du0) + std::abs(s.du1) + 1e-12;
            worstK = std::max(worstK, std::abs(hermiteAt(k, p) - curvature) / scaleK);
            worstS = std::max(worstS, std::abs(hermiteAt(du, p) - slope) / scaleS);
        }
        EXPECT_DOUBLE_EQ(hermiteAt(du, 0), s.du0);
        EXPECT_NEAR(hermiteAt(du, 1), s.du1, 1e-15);
    }
    // Curvature: rounding of positions near 1..5 m over h^2 L^2; slope: the central
    // difference's own h^2 u''' / 6 (u is a cubic), a few 1e-6 of the scale.
    EXPECT_LT(worstK, 2e-3);
    EXPECT_LT(worstS, 1e-5);
}

TEST(Quantity, PlateValueIsThePeakAndRangeHoldsEverySample) {
    StateGenerator g(5);
    for (int i = 0; i < 500; ++i) {
        const HermiteValues h{g.uniform(-1, 1), g.uniform(-8, 8), g.uniform(-1, 1), g.uniform(-8, 8)};
        double peak = 0, lo = 1e300, hi = -1e300;
        for (int k = 0; k <= 20000; ++k) {
            const double v = hermiteAt(h, k / 20000.0);
            if (std::abs(v) > std::abs(peak)) peak = v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        double rlo, rhi;
        hermiteRange(h, rlo, rhi);
        EXPECT_NEAR(plateValue(h), peak, 1e-7) << i;
        EXPECT_LE(rlo, lo + 1e-12);
        EXPECT_GE(rhi, hi - 1e-12);
        EXPECT_NEAR(rlo, lo, 1e-7);
        EXPECT_NEAR(rhi, hi, 1e-7);
    }
    // A constant and a linear one.
    EXPECT_EQ(plateValue(constantHermite(-3)), -3);
    EXPECT_EQ(plateValue({1, 2, 3, 2}), 3);
    EXPECT_EQ(plateValue({-5, 6, 1, 6}), -5);
}

TEST(Quantity, FieldIsTheStatesOwnAndSetFieldWritesIt) {
    StripState s = restState(1);
    s.f0 = 1, s.g0 = 2, s.f1 = 3, s.g1 = 4;
    const HermiteValues h = quantityHermite(s, 1, Quantity::Field);
    EXPECT_EQ(h.f0, 1);
    EXPECT_EQ(h.g1, 4);
    setField(s, constantHermite(7));
    EXPECT_EQ(s.f0, 7);
    EXPECT_EQ(s.g0, 0);
    EXPECT_EQ(s.f1, 7);
    EXPECT_EQ(s.g1, 0);
}

// ---- chain/quantity_spec.hpp: the names the commands and menus take

#include "chain/quantity_spec.hpp"
#include "io/json_input.hpp"

TEST(QuantitySpec, ParsesFieldsQuantitiesAndEnvelopes) {
    ChainInfo info;
    info.fields = {{"stress", "MPa"}, {"tension", "N"}, {"strain", "-"}};
    EXPECT_EQ(parseQuantitySpec(info, "").field, 0u);
    EXPECT_EQ(parseQuantitySpec(info, "tension").field, 1u);
    EXPECT_EQ(parseQuantitySpec(info, "field:tension").field, 1u);
    // A field may share a quantity's name: the bare name is the quantity, field: the field.
    EXPECT_EQ(parseQuantitySpec(info, "strain").quantity, Quantity::Strain);
    const QuantitySpec f = parseQuantitySpec(info, "field:strain");
    EXPECT_EQ(f.quantity, Quantity::Field);
    EXPECT_EQ(f.field, 2u);
    const QuantitySpec m = parseQuantitySpec(info, "max:curvature");
    EXPECT_EQ(m.quantity, Quantity::Curvature);
    EXPECT_EQ(m.envelope, Envelope::Max);
    EXPECT_EQ(quantitySpecName(info, m), "max:curvature");
    EXPECT_EQ(quantityTitle(info, m), "max curvature [1/m]");
    EXPECT_EQ(quantitySpecName(info, parseQuantitySpec(info, "range:tension")), "range:field:tension");
    EXPECT_EQ(quantityTitle(info, parseQuantitySpec(info, "tension")), "tension [N]");
    EXPECT_EQ(quantityTitle(info, parseQuantitySpec(info, "strain")), "strain");
}

TEST(QuantitySpec, AnUnknownNameListsWhatThereIs) {
    ChainInfo info;
    info.fields = {{"stress", "MPa"}};
    for (const char* bad : {"stres", "max:", "field:", "max:max:strain", "mean:strain", "field:twist"}) {
        try {
            parseQuantitySpec(info, bad);
            ADD_FAILURE() << bad;
        } catch (const InputError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(std::string("'") + bad + "'"), std::string::npos) << m;
            EXPECT_NE(m.find("fields: stress; quantities: strain, twist"), std::string::npos) << m;
        }
    }
}
