// `stripview gallery -o DIR`: the paper's comparison figures (Fig. 5, 7, 9a-f) as PNGs.
#include <sys/stat.h>

#include <iostream>

#include "app/commands.hpp"
#include "app/gallery_scenes.hpp"
#include "app/render_scene.hpp"

namespace stripview::app {

namespace {

struct GalleryArgs {
    std::string dir;
    int samples = 4;
    std::string only;
};

int runGallery(const GalleryArgs& a) {
    if (mkdir(a.dir.c_str(), 0755) != 0 && errno != EEXIST) {
        std::cerr << "stripview gallery: cannot create " << a.dir << "\n";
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
            std::cerr << "wrote " << path << "\n";
            ++written;
        } catch (const std::exception& ex) {
            std::cerr << "stripview gallery: " << e.name << ": " << ex.what() << "\n";
            return kExitFailure;
        }
    }
    if (written == 0) {
        std::cerr << "stripview gallery: no scene named '" << a.only << "'\n";
        return kExitBadInput;
    }
    return kExitOk;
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
