// The JSON readers name the key of every failure.
#include <gtest/gtest.h>

#include <limits>

#include "io/json_input.hpp"

using namespace stripview;

namespace {

std::string inputErrorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const char* kState = R"({"A":[-1,0,0],"B":[1,0,0],"phi0":0,"phi1":0.1,"du0":0,"du1":0})";

}  // namespace

TEST(JsonInput, ParsesAStateWithOptionalFieldDefaults) {
    const StripState s = parseStripState(Json::parse(kState), "state");
    EXPECT_EQ(s.B, glm::dvec3(1, 0, 0));
    EXPECT_EQ(s.phi1, 0.1);
    EXPECT_EQ(s.f0, 0.0);
}

TEST(JsonInput, ErrorsNameTheKeyPath) {
    Json j = Json::parse(kState);
    j.erase("du1");
    EXPECT_EQ(inputErrorOf([&] { parseStripState(j, "state"); }), "state.du1: missing");
    j = Json::parse(kState);
    j["phi0"] = "zero";
    EXPECT_EQ(inputErrorOf([&] { parseStripState(j, "state"); }), "state.phi0: expected a number, got string");
    j = Json::parse(kState);
    j["A"] = {1, 2};
    EXPECT_EQ(inputErrorOf([&] { parseStripState(j, "state"); }), "state.A: expected an array of 3 numbers");
    j = Json::parse(kState);
    j["B"][1] = std::numeric_limits<double>::infinity();
    EXPECT_NE(inputErrorOf([&] { parseStripState(j, "strips[3]"); }).find("strips[3].B"), std::string::npos);
    EXPECT_EQ(inputErrorOf([&] { parseJson("{\"a\": ", "scene.json"); }).rfind("scene.json: malformed JSON", 0), 0u);
    EXPECT_EQ(inputErrorOf([&] { parseDeformOptions(Json::parse(R"({"mode":"fast"})"), ""); }),
              "mode: expected one of exact|simplified");
    EXPECT_EQ(inputErrorOf([&] { parseDeformOptions(Json::parse(R"({"rigid_ends":1})"), ""); }),
              "rigid_ends: expected true or false, got number");
}
