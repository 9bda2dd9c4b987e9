// compare_png EXPECTED ACTUAL THRESHOLD MAX_OUTLIER_FRACTION: exit 0 when at most that
// fraction of pixels differ by more than THRESHOLD in a channel; writes ACTUAL.diff.png else.
#include <cstdio>
#include <cstdlib>

#include "image/image.hpp"

int main(int argc, char** argv) {
    if (argc != 5) {
        std::fprintf(stderr, "usage: compare_png EXPECTED ACTUAL THRESHOLD MAX_OUTLIER_FRACTION\n");
        return 2;
    }
    try {
        const stripview::Image a = stripview::readPng(argv[1]), b = stripview::readPng(argv[2]);
        const stripview::ImageDiff d = stripview::compareImages(a, b, std::atoi(argv[3]));
        const double fraction = double(d.differingPixels) / (double(a.width) * a.height);
        std::printf("%s vs %s: %d pixels over %s (%.3f%%), max %d, mean %.4f\n", argv[1], argv[2], d.differingPixels,
                    argv[3], 100 * fraction, d.maxChannelDiff, d.meanChannelDiff);
        if (fraction > std::atof(argv[4])) {
            stripview::writePng(d.diffImage, std::string(argv[2]) + ".diff.png");
            return 1;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "compare_png: %s\n", e.what());
        return 2;
    }
    return 0;
}
