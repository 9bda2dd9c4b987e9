// `stripview gallery -o DIR`: the paper's comparison figures (Fig. 5, 7, 9a-f) as PNGs.
#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "app/commands.hpp"
#include "app/gallery_scenes.hpp"
#include "app/render_scene.hpp"
#include "io/text.hpp"

namespace stripview::app {

namespace {

struct GalleryArgs {
    std::string dir;
    int samples = 4;
    std::string only;
};

int runGallery(const GalleryArgs& a) {
    // A bad --only is bad input: said before anything, not after an empty directory exists.
    bool known = a.only.empty();
    for (const gallery::EmbeddedScene& e : gallery::scenes()) known = known || e.name == a.only;
    if (!known) {
        std::cerr << "stripview gallery: --only: no scene named '" << printable(a.only) << "'\n";
        return kExitBadInput;
    }
    if (mkdir(a.dir.c_str(), 0755) != 0 && errno != EEXIST) {
        std::cerr << "stripview gallery: cannot create " << printable(a.dir) << ": " << std::strerror(errno) << "\n";
        return kExitFailure;
    }
    RenderSettings s;
    s.samples = a.samples;
    int written = 0;
    for (const gallery::EmbeddedScene& e : gallery::scenes()) {
        if (!a.only.empty() && e.name != a.only) continue;
        try {
            const Scene scene = parseScene(parseJson(e.json, e.name + ".json"), e.name + ".json");
            const std::string path = a.dir + "/" + e.name + ".png";
            writePng(renderSceneOffscreen(scene, s), path);
            std::cerr << "wrote " << printable(path) << "\n";
            ++written;
        } catch (const std::exception& ex) {
            std::cerr << "stripview gallery: " << e.name << ": " << ex.what() << "\n";
            return kExitFailure;
        }
    }
    return written > 0 ? kExitOk : kExitFailure;
}

}  // namespace

CommandRun addGalleryCommand(CLI::App& app) {
    auto args = std::make_shared<GalleryArgs>();
    CLI::App* cmd = app.add_subcommand("gallery", "Render the paper's comparison figures (Fig. 5, 7, 9a-f)");
    cmd->add_option("-o,--output", args->dir, "Output directory")->required();
    cmd->add_option("--samples", args->samples, "Antialiasing samples")->check(CLI::Range(1, 16));
    cmd->add_option("--only", args->only, "Render only this figure (e.g. fig5-exact-vs-simplified)");
    return [args] { return runGallery(*args); };
}

}  // namespace stripview::app
