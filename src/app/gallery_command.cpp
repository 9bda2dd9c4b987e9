// `stripview gallery -o DIR`: the paper's comparison figures (Fig. 5, 7, 9a-f) as PNGs.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>
#include <vector>

#include "app/commands.hpp"
#include "app/gallery_scenes.hpp"
#include "app/render_scene.hpp"
#include "io/interrupt.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "image/image.hpp"

namespace stripview::app {

namespace {

struct GalleryArgs {
    std::string dir;
    int samples = 4;
    std::string only;
};

// The output folder, made when missing; a folder this run made goes again (also on Ctrl-C)
// unless the gallery is written.
class GalleryFolder {
public:
    explicit GalleryFolder(const std::string& path) : path_(path) {
        const InterruptsHeld held;  // made and registered as one step
        if (::mkdir(path.c_str(), 0755) == 0) {
            made_ = RegisteredTemporary(path);
            madeHere_ = true;
        } else if (errno != EEXIST) {
            throw OutputError("cannot create " + printable(path) + ": " + std::strerror(errno));
        }
    }
    ~GalleryFolder() {
        if (madeHere_ && !kept_) ::rmdir(path_.c_str());
    }
    void keep() {
        kept_ = true;
        made_.release();
    }

private:
    std::string path_;
    RegisteredTemporary made_;
    bool madeHere_ = false, kept_ = false;
};

// Every picture drawn into a temporary first, then all put in place at once: a failure or
// Ctrl-C leaves the folder as it was.
int writeGallery(const GalleryArgs& a) {
    GalleryFolder folder(a.dir);
    RenderSettings s;
    s.samples = a.samples;
    std::vector<OutputFile> pictures;
    for (const gallery::EmbeddedScene& e : gallery::scenes()) {
        if (!a.only.empty() && e.name != a.only) continue;
        try {
            const Scene scene = parseScene(parseJson(e.json, e.name + ".json"), e.name + ".json");
            OutputFile png = OutputFile::create(a.dir + "/" + e.name + ".png");
            const std::vector<uint8_t> bytes = encodePng(renderSceneOffscreen(scene, s));
            png.write(bytes.data(), bytes.size());
            pictures.push_back(std::move(png));
        } catch (const std::exception& ex) {
            std::cerr << "stripview gallery: " << e.name << ": " << ex.what() << "\n";
            return kExitFailure;
        }
    }
    {
        const InterruptsHeld held;  // all of them, or (before) none
        for (OutputFile& png : pictures) png.commit();
        folder.keep();
    }
    for (const OutputFile& png : pictures) std::cerr << "wrote " << printable(png.path()) << "\n";
    return pictures.empty() ? kExitFailure : kExitOk;
}

int runGallery(const GalleryArgs& a) {
    if (isStdoutName(a.dir)) {
        std::cerr << "stripview gallery: -o: gallery writes a folder of pictures, not standard output\n";
        return kExitBadInput;
    }
    // A bad --only is bad input: said before anything, not after an empty directory exists.
    bool known = a.only.empty();
    for (const gallery::EmbeddedScene& e : gallery::scenes()) known = known || e.name == a.only;
    if (!known) {
        std::cerr << "stripview gallery: --only: no scene named '" << printable(a.only) << "'\n";
        return kExitBadInput;
    }
    try {
        return writeGallery(a);
    } catch (const std::exception& ex) {
        std::cerr << "stripview gallery: " << ex.what() << "\n";
        return kExitFailure;
    }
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
