// The bounds every JSON input meets before it is parsed (depth, values), the deform options a
// layer inherits, and the output that is an input (issue 35).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/limits.hpp"
#include "io/input_file.hpp"
#include "io/json_input.hpp"
#include "io/output_file.hpp"
#include "support/temp_dir.hpp"

using namespace stripview;

// A namespace of its own, whose names hide those of the other files of a unity batch.
namespace json_bounds {

std::string boundsErrorOf(const std::string& text) {
    try {
        parseJson(text, "in.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string outputErrorOf(const std::string& output, const std::vector<std::string>& inputs) {
    try {
        checkOutputIsNotInput(output, inputs);
    } catch (const InputFileError& e) {
        return e.what();
    }
    return "";
}

std::string nest(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }


TEST(JsonBounds, DepthUpToTheBoundParsesOneMoreIsRefusedWithItsByte) {
    EXPECT_EQ(boundsErrorOf(nest(limits::kMaxJsonDepth)), "");
    EXPECT_EQ(boundsErrorOf("{\"a\": " + nest(limits::kMaxJsonDepth - 1) + "}"), "");
    EXPECT_EQ(boundsErrorOf(nest(limits::kMaxJsonDepth + 1)),
              "in.json: JSON nested deeper than 64 levels at byte 65 (docs/limits.md)");
    EXPECT_EQ(boundsErrorOf("{\"a\": " + nest(limits::kMaxJsonDepth) + "}"),
              "in.json: JSON nested deeper than 64 levels at byte 70 (docs/limits.md)");
}

TEST(JsonBounds, BracketsInStringsAndEscapedQuotesAreNotNesting) {
    const std::string brackets(10000, '[');
    EXPECT_EQ(boundsErrorOf("{\"" + brackets + "\": \"" + brackets + "\"}"), "");
    // An escaped quote does not end the string; an escaped backslash before the quote does.
    EXPECT_EQ(boundsErrorOf("[\"\\\"" + brackets + "\"]"), "");
    EXPECT_NE(boundsErrorOf("[\"\\\\\"" + nest(100) + "]").find("nested deeper"), std::string::npos);
    // Closing brackets never make the count negative: unbalanced text is the parser's to name.
    EXPECT_NE(boundsErrorOf("]]]" + nest(100)).find("malformed JSON at byte 1"), std::string::npos);
}

TEST(JsonBounds, ValuesUpToTheBoundParseOneMoreIsRefused) {
    // [0,0,...]: the array and its numbers; keys and strings count as values too.
    std::string text = "[0";
    for (size_t i = 2; i < limits::kMaxJsonValues; ++i) text += ",0";
    text += "]";
    EXPECT_EQ(boundsErrorOf(text), "");
    text.insert(1, "\"s\",");
    EXPECT_NE(boundsErrorOf(text).find("in.json: more than 4194304 JSON values (docs/limits.md)"), std::string::npos)
        << boundsErrorOf(text);
    EXPECT_EQ(boundsErrorOf(R"({"k": -12.5e3, "t": true, "n": null, "s": "x"})"), "");
}

TEST(JsonBounds, ALayerInheritsTheDeformOptionsItDoesNotGive) {
    DeformOptions base;
    base.mode = KinematicsMode::Simplified;
    base.rigidEnds = false;
    base.normal = NormalMode::Rotated;
    const DeformOptions o = parseDeformOptions(Json::parse(R"({"mode": "exact"})"), "overlay", base);
    EXPECT_EQ(o.mode, KinematicsMode::Exact);
    EXPECT_FALSE(o.rigidEnds);
    EXPECT_EQ(o.normal, NormalMode::Rotated);
    const DeformOptions d = parseDeformOptions(Json::parse("{}"), "");
    EXPECT_EQ(d.mode, KinematicsMode::Exact);
    EXPECT_TRUE(d.rigidEnds);
    EXPECT_EQ(d.normal, NormalMode::Exact);
}

TEST(JsonBounds, AnOutputIsNoneOfTheInputsByIdentity) {
#ifdef __EMSCRIPTEN__
    GTEST_SKIP() << "the command line's check; Node's file system as wasm sees it has no hard links";
#endif
    const test::TempDir tmp;
    const std::string& dir = tmp.path;
    const std::string in = dir + "/in.svr", other = dir + "/other.svr";
    std::ofstream(in) << "x";
    std::ofstream(other) << "y";
    ASSERT_EQ(::link(in.c_str(), (dir + "/hard").c_str()), 0);
    ASSERT_EQ(::symlink(in.c_str(), (dir + "/soft").c_str()), 0);
    EXPECT_EQ(outputErrorOf(in, {"", in}), "-o: " + in + " is the input " + in + " (it would be replaced; name another output)");
    EXPECT_NE(outputErrorOf(dir + "/./in.svr", {in}), "");
    EXPECT_NE(outputErrorOf(dir + "/hard", {in}), "");
    EXPECT_NE(outputErrorOf(dir + "/soft", {in}), "");
    EXPECT_NE(outputErrorOf(in, {other, dir + "/soft"}), "");  // the input a symlink to the output
    EXPECT_EQ(outputErrorOf(other, {in}), "");
    EXPECT_EQ(outputErrorOf(dir + "/new.svr", {in}), "");  // a new name
    EXPECT_EQ(outputErrorOf("-", {"-", in}), "");          // standard output
    EXPECT_EQ(outputErrorOf(in, {"", dir + "/missing"}), "");
}

}  // namespace json_bounds
