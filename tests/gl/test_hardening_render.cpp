// The camera fit and the auto zoom of a rendered chain use only what is drawn (issue 16): one
// Inf or 1e308 plate used to stretch the fit over the whole range, leaving a blank image.
#include <gtest/gtest.h>

#include <string>

#include "image/image.hpp"
#include "support/run_process.hpp"

using namespace stripview;
namespace t = stripview::test;

namespace {

// Pixels that are not the white background.
size_t inked(const Image& img) {
    size_t n = 0;
    for (size_t i = 0; i < img.rgba.size(); i += 4)
        n += img.rgba[i] < 250 || img.rgba[i + 1] < 250 || img.rgba[i + 2] < 250;
    return n;
}

}  // namespace

TEST(HardeningRender, AnAbsurdPlateDoesNotBlankTheImage) {
    t::TempDir d;
    std::string csv =
        "# plate_type,outer,0.0087,0.0137,0.006,0.0014,0.0104,0.003\n"
        "frame_time,plate,type,Ax,Ay,Az,Bx,By,Bz,phi0,phi1,du0,du1\n";
    for (int i = 0; i < 8; ++i)
        csv += "0," + std::to_string(i) + ",0," + std::to_string(0.0087 * i) + ",0,0," + std::to_string(0.0087 * (i + 1)) +
               ",0,0,0,0,0,0\n";
    for (const char* bad : {"1e308", "inf"}) {
        SCOPED_TRACE(bad);
        const std::string path = d.file("c.csv", csv + "0,8,0," + bad + ",0,0,0.08,0,0,0,0,0,0\n");
        const std::string png = d / "c.png";
        const auto r = t::runStripview("render " + t::shellQuote(path) + " --zoom auto --no-legend --width 320 --height 200 -o " +
                                       t::shellQuote(png));
        ASSERT_EQ(r.status, 0) << r.err;
        EXPECT_NE(r.err.find("plate 8: A.x is"), std::string::npos) << r.err;
        EXPECT_GT(inked(readPng(png)), size_t(320 * 200 / 20)) << "the eight good plates fill the view";
    }
}
