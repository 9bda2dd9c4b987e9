// Conformance vectors of the spec (tests/data/vectors.json, copied from the spec, computed
// by an independent implementation): positions, rotated normals and field to ~1e-12.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/strip.hpp"
#include "io/json_input.hpp"

using namespace stripview;

namespace {

Json loadVectors() {
    std::ifstream in(STRIPVIEW_TEST_DATA "/vectors.json");
    std::stringstream ss;
    ss << in.rdbuf();
    return parseJson(ss.str(), "vectors.json");
}

glm::dvec3 vec3(const Json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

}  // namespace

TEST(ConformanceVectors, AllCasesMatchInDouble) {
    const Json doc = loadVectors();
    const Json& cases = doc.at("cases");
    ASSERT_EQ(cases.size(), 112u);
    double worstPosition = 0, worstNormal = 0, worstField = 0;
    for (const Json& c : cases) {
        SCOPED_TRACE(c.at("name").get<std::string>());
        const Json& in = c.at("input");
        const double l = in.at("l").get<double>();
        const StripState s = parseStripState(in.at("state"), "state");
        DeformOptions o = parseDeformOptions(in, "");
        o.normal = NormalMode::Rotated;
        const StripFrame<double> f = prepareStrip(s, l, in.at("zoom").get<double>());
        const Json& pts = in.at("points");
        const Json& exp = c.at("expected");
        ASSERT_EQ(pts.size(), exp.at("points").size());
        for (size_t i = 0; i < pts.size(); ++i) {
            const DeformedVertex<double> v = deformVertex(f, l, vec3(pts[i]), glm::normalize(vec3(c.at("normals_in")[i])), o);
            const double dp = glm::length(v.position - vec3(exp.at("points")[i]));
            const double dn = glm::length(v.normal - vec3(exp.at("rotated_normals")[i]));
            const double df = std::abs(v.field - exp.at("field")[i].get<double>());
            EXPECT_LT(dp, 1e-12 * l) << "point " << i;
            EXPECT_LT(dn, 1e-12) << "normal " << i;
            EXPECT_LT(df, 1e-12) << "field " << i;
            worstPosition = std::max(worstPosition, dp);
            worstNormal = std::max(worstNormal, dn);
            worstField = std::max(worstField, df);
        }
    }
    RecordProperty("worst_position_error", std::to_string(worstPosition));
    std::printf("conformance: worst |dR| %.3g, |dn| %.3g, |df| %.3g\n", worstPosition, worstNormal, worstField);
}
