// `stripview deform` as a user runs it: stdin JSON in, stdout JSON out, exit status.
#include <gtest/gtest.h>

#include "core/strip.hpp"
#include "io/json_input.hpp"
#include "support/run_process.hpp"

using namespace stripview;
using stripview::test::runStripview;

namespace {

Json request() {
    return Json::parse(R"({"l": 2.0,
      "state": {"A":[-1,0,0], "B":[1,0,0], "phi0":0, "phi1":0, "du0":0, "du1":0,
                "f0":0, "g0":0, "f1":0, "g1":0},
      "zoom": 1.0, "mode": "exact", "rigid_ends": true, "normal": "exact",
      "points": [[-1.4, 0.2, 0.01], [0.3, -0.1, 0.02], [1.2, 0.0, -0.03]],
      "normals": [[0,0,1], [0,1,0], [1,0,0]]})");
}

void expectDeformRefused(const Json& doc, const std::string& key) {
    const auto r = runStripview("deform", doc.dump());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

}  // namespace

TEST(DeformCli, RestStatePrintsThePointsUnchanged) {
    const auto r = runStripview("deform", request().dump());
    ASSERT_EQ(r.status, 0) << r.err;
    const Json out = Json::parse(r.out);
    const Json in = request();
    for (size_t i = 0; i < 3; ++i)
        for (size_t c = 0; c < 3; ++c) {
            EXPECT_EQ(out["points"][i][c].get<double>(), in["points"][i][c].get<double>());
            EXPECT_EQ(out["normals"][i][c].get<double>(), in["normals"][i][c].get<double>());
        }
    EXPECT_EQ(out["field"].size(), 3u);
}

TEST(DeformCli, OptionalKeysHaveTheirDefaults) {
    Json j = request();
    for (const char* k : {"zoom", "mode", "rigid_ends", "normal", "normals"}) j.erase(k);
    for (const char* k : {"f0", "g0", "f1", "g1"}) j["state"].erase(k);
    const auto r = runStripview("deform", j.dump());
    ASSERT_EQ(r.status, 0) << r.err;
    const Json out = Json::parse(r.out);
    EXPECT_FALSE(out.contains("normals"));
    EXPECT_EQ(out["points"][1][0].get<double>(), 0.3);
}

TEST(DeformCli, BentTwistedStateMatchesTheLibraryToFullPrecision) {
    Json j = request();
    j["state"] = {{"A", {-0.98, 0.01, 0.0}}, {"B", {1.01, 0.03, 0.02}}, {"phi0", 0.1}, {"phi1", -0.2},
                  {"du0", 0.15}, {"du1", -0.05}, {"f0", 1}, {"g0", 0.5}, {"f1", 2}, {"g1", -1}};
    j["zoom"] = 3.0;
    const auto r = runStripview("deform", j.dump());
    ASSERT_EQ(r.status, 0) << r.err;
    const Json out = Json::parse(r.out);
    const StripState s = parseStripState(j["state"], "state");
    const StripFrame<double> f = prepareStrip(s, 2.0, 3.0);
    for (size_t i = 0; i < 3; ++i) {
        const glm::dvec3 p(j["points"][i][0], j["points"][i][1], j["points"][i][2]);
        const glm::dvec3 n(j["normals"][i][0], j["normals"][i][1], j["normals"][i][2]);
        const DeformedVertex<double> v = deformVertex(f, 2.0, p, n, DeformOptions{});
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(out["points"][i][c].get<double>(), v.position[c]);  // %.17g round-trips
            EXPECT_EQ(out["normals"][i][c].get<double>(), v.normal[c]);
            EXPECT_TRUE(std::isfinite(out["points"][i][c].get<double>()));
        }
        EXPECT_EQ(out["field"][i].get<double>(), v.field);
        EXPECT_NE(out["points"][i][1].get<double>(), j["points"][i][1].get<double>());
    }
}

TEST(DeformCli, MalformedJson) {
    const auto r = runStripview("deform", "{\"l\": 2.0, ");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("malformed JSON"), std::string::npos) << r.err;
}

TEST(DeformCli, EmptyInput) {
    const auto r = runStripview("deform", "");
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out, "");
}

TEST(DeformCli, NotAnObject) { expectDeformRefused(Json::array({1, 2}), "document"); }

TEST(DeformCli, EachMissingRequiredKey) {
    for (const char* k : {"l", "state", "points"}) {
        Json j = request();
        j.erase(k);
        SCOPED_TRACE(k);
        expectDeformRefused(j, std::string(k) + ": missing");
    }
    for (const char* k : {"A", "B", "phi0", "phi1", "du0", "du1"}) {
        Json j = request();
        j["state"].erase(k);
        SCOPED_TRACE(k);
        expectDeformRefused(j, std::string("state.") + k + ": missing");
    }
}

TEST(DeformCli, WrongTypes) {
    struct Case { const char* pointer; Json value; const char* key; };
    const Case cases[] = {
        {"/l", "2", "l:"},
        {"/zoom", true, "zoom:"},
        {"/mode", "fast", "mode:"},
        {"/normal", 3, "normal:"},
        {"/rigid_ends", "yes", "rigid_ends:"},
        {"/state", Json::array(), "state:"},
        {"/state/A", Json::array({1, 2}), "state.A:"},
        {"/state/du0", Json::object(), "state.du0:"},
        {"/state/g1", "x", "state.g1:"},
        {"/points", 5, "points:"},
        {"/points/1", Json::array({1, "a", 3}), "points[1][1]"},
        {"/normals", Json::array({Json::array({0, 0, 1})}), "normals:"},
        {"/normals/2", Json::array({0, 0, 0}), "normals[2]"},
    };
    for (const Case& c : cases) {
        Json j = request();
        j[Json::json_pointer(c.pointer)] = c.value;
        SCOPED_TRACE(c.pointer);
        expectDeformRefused(j, c.key);
    }
}

TEST(DeformCli, NonFiniteAndOutOfRangeNumbers) {
    // JSON has no NaN; the closest a file gets is an overflowing literal, read as Inf.
    const std::string text = request().dump();
    auto replaced = [&](const std::string& from, const std::string& to) {
        std::string t = text;
        t.replace(t.find(from), from.size(), to);
        return t;
    };
    for (const auto& [from, to, key] :
         {std::tuple<std::string, std::string, std::string>{"\"phi1\":0", "\"phi1\":1e999", "\"phi1\""},
          {"\"l\":2.0", "\"l\":-1e999", "\"l\""},
          {"\"l\":2.0", "\"l\":0", "l: must be > 0"},
          {"\"l\":2.0", "\"l\":-2", "l: must be > 0"},
          {"\"zoom\":1.0", "\"zoom\":-3", "zoom: must be >= 0"},
          {"[-1.4,0.2,0.01]", "[-1.4,1e999,0.01]", "\"points\""}}) {
        SCOPED_TRACE(to);
        const auto r = runStripview("deform", replaced(from, to));
        EXPECT_EQ(r.status, 2) << r.err;
        EXPECT_EQ(r.out, "");
        EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    }
}

TEST(DeformCli, UnknownOptionIsAUsageError) {
    const auto r = runStripview("deform --frobnicate", request().dump());
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.out.find("points"), std::string::npos);
}
