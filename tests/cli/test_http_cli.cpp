// Results read over HTTP by range requests (io/http_file.hpp) from a real nginx started by
// scripts/serve-web.sh: the same picture and summary as the local file from a fraction of
// its bytes, a server without range support, and every failure as one line.
#include <gtest/gtest.h>

#include <fcntl.h>

#include <nlohmann/json.hpp>

#include "image/image.hpp"
#include "support/files.hpp"
#include "support/nginx.hpp"
#include "support/run_process.hpp"
#include "support/temp_dir.hpp"

using namespace stripview;
using stripview::test::runStripview;
using stripview::test::shellQuote;

namespace http_cli_test {

#define SKIP_WITHOUT_CURL()                                                          \
    if (!STRIPVIEW_WITH_CURL) GTEST_SKIP() << "built without libcurl: URLs refused"; \
    do {                                                                             \
    } while (0)

nlohmann::json summary(const std::string& input) {
    const auto r = runStripview("info " + shellQuote(input) + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
    nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
    j.erase("file");
    j.erase("bytes");
    return j;
}

}  // namespace http_cli_test

using namespace http_cli_test;

TEST(HttpCli, ARunAtAUrlGivesTheLocalPictureAndSummaryFromAFractionOfItsBytes) {
    SKIP_WITHOUT_CURL();
    STRIPVIEW_NATIVE_RELEASE_ONLY();  // render draws with GL to the end
    const test::TempDir d;
    ASSERT_EQ(runStripview("demo --links 100 --across 4 --frames 120 -o " + shellQuote(d / "run.svr")).status, 0);
    const uint64_t size = test::readFile(d / "run.svr").size();
    test::Nginx web(d.path);
    if (!web.skip.empty()) GTEST_SKIP() << web.skip;
    // A fixed zoom and range: the picture reads the frames at its time, not the whole run.
    const std::string look = " --zoom 100 --range fixed --range-min 0 --range-max 600 --time 0.9 --width 320 --height 180";
    const auto local = runStripview("render " + shellQuote(d / "run.svr") + look + " -o " + shellQuote(d / "local.png"));
    ASSERT_EQ(local.status, 0) << local.err;
    const auto remote = runStripview("render " + web.url("run.svr") + look + " -o " + shellQuote(d / "remote.png"));
    ASSERT_EQ(remote.status, 0) << remote.err;
    const Image a = readPng(d / "local.png"), b = readPng(d / "remote.png");
    EXPECT_TRUE(a.rgba == b.rgba && a.width == 320) << "the same picture from the URL";
    size_t requests = 0;
    const uint64_t fetched = web.bytesSent("run.svr", &requests);
    EXPECT_LT(fetched, size / 4) << fetched << " of " << size << " bytes in " << requests << " requests";
    EXPECT_GE(requests, 1u);
    std::printf("render over HTTP: %llu of %llu bytes in %zu requests\n", (unsigned long long)fetched,
                (unsigned long long)size, requests);
    // Every frame: the same summary as the file on disk.
    EXPECT_EQ(summary(web.url("run.svr")), summary(d / "run.svr"));
}

TEST(HttpCli, AServerWithoutRangesIsReadWholeBelowTheLimit) {
    SKIP_WITHOUT_CURL();
    const test::TempDir d;
    ASSERT_EQ(runStripview("demo --links 60 --across 2 --frames 10 -o " + shellQuote(d / "small.svr")).status, 0);
    test::Nginx web(d.path, /*ranges=*/false);
    if (!web.skip.empty()) GTEST_SKIP() << web.skip;
    const auto r = runStripview("info " + web.url("small.svr") + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("the server ignores Range requests; read whole (171607 bytes)"), std::string::npos) << r.err;
    size_t requests = 0;
    EXPECT_EQ(web.bytesSent("small.svr", &requests), 171607u);
    EXPECT_EQ(requests, 1u) << "one download, not one per read";
}

TEST(HttpCli, EveryFailureIsOneLine) {
    SKIP_WITHOUT_CURL();
    const test::TempDir d;
    d.file("notes.svr", "these are not results\n");
    test::Nginx web(d.path);
    if (!web.skip.empty()) GTEST_SKIP() << web.skip;
    auto oneLine = [](const test::ProcessResult& r, int status, const std::string& part) {
        EXPECT_EQ(r.status, status) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
        EXPECT_EQ(r.out, "");
    };
    oneLine(runStripview("info " + web.url("missing.svr")), 2, web.url("missing.svr") + ": HTTP 404 Not Found");
    oneLine(runStripview("info " + web.url("notes.svr")), 2, "not a stripview results file");
    oneLine(runStripview("render " + web.url("missing.svr") + " -o " + shellQuote(d / "x.png")), 2, "HTTP 404");
    EXPECT_FALSE(test::exists(d / "x.png"));
    // Nobody listening: the network's failure, exit 1.
    const std::string closed = "http://127.0.0.1:" + std::to_string(web.port() == 1 ? 2 : 1) + "/runs/a.svr";
    const auto r = runStripview("info " + closed);
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_NE(r.err.find(closed + ": "), std::string::npos) << r.err;
}

// The web page's link (Copy link: ?src= relative to the page, start keys, the view as the
// hash, percent-encoded as a browser may write it): `render --state LINK` reads the run at
// its URL and draws what the view state says, the same pixels as the local file with the same
// state; with an input given, the link's view over that local copy.
TEST(HttpCli, RenderTakesThePagesLinkWithItsRunAndView) {
    SKIP_WITHOUT_CURL();
    STRIPVIEW_NATIVE_RELEASE_ONLY();  // render draws with GL to the end
    const test::TempDir d;
    ASSERT_EQ(runStripview("demo --links 60 --across 2 --frames 10 -o " + shellQuote(d / "run.svr")).status, 0);
    test::Nginx web(d.path);
    if (!web.skip.empty()) GTEST_SKIP() << web.skip;
    const std::string page = web.url("run.svr").substr(0, web.url("run.svr").find("/runs/")) + "/index.html";
    const std::string link = page + "?src=runs%2Frun.svr&canvas=640x360&range=frame#zoom=120&time=0.3&mode=simplified&map=coolwarm";
    const std::string size = " --width 320 --height 180";
    const auto local = runStripview("render " + shellQuote(d / "run.svr") +
                                    " --state 'range=frame&zoom=120&time=0.3&mode=simplified&map=coolwarm'" + size +
                                    " -o " + shellQuote(d / "local.png"));
    ASSERT_EQ(local.status, 0) << local.err;
    const auto linked = runStripview("render --state " + shellQuote(link) + size + " -o " + shellQuote(d / "link.png"));
    ASSERT_EQ(linked.status, 0) << linked.err;
    const auto copy = runStripview("render " + shellQuote(d / "run.svr") + " --state " + shellQuote(link) + size +
                                   " -o " + shellQuote(d / "copy.png"));
    ASSERT_EQ(copy.status, 0) << copy.err;
    const Image a = readPng(d / "local.png"), b = readPng(d / "link.png"), c = readPng(d / "copy.png");
    const Image demo = [&] {
        EXPECT_EQ(runStripview("render --state 'range=frame&zoom=120&time=0.3&mode=simplified&map=coolwarm'" + size +
                               " -o " + shellQuote(d / "demo.png")).status, 0);
        return readPng(d / "demo.png");
    }();
    EXPECT_TRUE(a.rgba == b.rgba && a.width == 320) << "the link's run and view";
    EXPECT_TRUE(a.rgba == c.rgba) << "the link's view over a local copy";
    EXPECT_FALSE(a.rgba == demo.rgba) << "not the demo chain";
    size_t requests = 0;
    EXPECT_GT(web.bytesSent("run.svr", &requests), 0u) << "read from the link's src";
    // A bad view key in the link: one line naming it.
    const auto bad = runStripview("render --state " + shellQuote(page + "?src=runs/run.svr#zoom=oops") + size + " -o " +
                                  shellQuote(d / "bad.png"));
    EXPECT_EQ(bad.status, 2) << bad.err;
    EXPECT_NE(bad.err.find("zoom"), std::string::npos) << bad.err;
}
