#include "app/export_glb.hpp"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "chain/gltf_export.hpp"
#include "image/colormap.hpp"
#include "io/number_format.hpp"
#include "io/output_file.hpp"
#include "io/text.hpp"
#include "viewer/chain_view.hpp"
#include "viewer/scene.hpp"
#include "viewer/stopwatch.hpp"

namespace stripview::app {

namespace {

// Past this a .glb is refused before any frame is read: it is built in memory, and web viewers
// load it whole (GLB's own limit is 4 GiB).
constexpr uint64_t kMaxGlbBytes = uint64_t(1) << 30;

void checkOptions(const ChainInputArgs& chain, const GlbExportArgs& a) {
    if (!a.format.empty() && a.format != "glb") throw InputError("--format " + a.format + ": the output ends in .glb");
    if (a.allFrames) throw InputError("--all-frames: a .glb holds the run's frames already (--every N for fewer)");
    if (a.ascii) throw InputError("--ascii: only for vtp");
    if (a.noColor) throw InputError("--no-color: a .glb always has the field's colours");
    if (chain.frame >= 0) throw InputError("--frame: a .glb holds the run's frames (--every N), not one");
    for (const ChainInputArgs::Given& g : chain.given)
        if (g.key == "time") throw InputError(g.option + ": a .glb holds the run's frames (--every N), not one time");
    if (a.every < 1) throw InputError("--every: expected a whole number >= 1, got " + std::to_string(a.every));
}

std::string megabytes(uint64_t bytes) { return formatFixed(double(bytes) / 1e6, 1) + " MB"; }

}  // namespace

int exportGlb(const ChainInputArgs& chain, const std::string& output, const GlbExportArgs& a) {
    const std::string name = printable(chainInputName(chain));
    return reportFailures("export", name, [&] {
        checkOptions(chain, a);
        const ViewSettings settings = chainSettings(chain);
        checkOutputName(output, OutputOptions{});
        checkOutputIsNotInput(output, chainInputFiles(chain));
        std::unique_ptr<FrameSource> source = openChainInput(chain);
        const ChainInfo& info = source->info();
        const ChainView& v = settings.view;
        const auto start = std::chrono::steady_clock::now();

        const std::vector<SceneMesh> scene = plateMeshes(info, v.tessellation);
        std::vector<Mesh> plates;
        for (const SceneMesh& s : scene) plates.push_back(s.mesh);
        const std::vector<Mesh> bodies = bodyMeshes(info);
        std::vector<size_t> picked;
        for (size_t k = 0; k < info.frameCount(); k += size_t(a.every)) picked.push_back(k);
        const uint64_t guess = estimateGlbBytes(info, plates, bodies, picked.size());
        if (guess > kMaxGlbBytes)
            throw InputError(output + ": about " + megabytes(guess) + " for " + std::to_string(picked.size()) +
                             " frames, more than the " + megabytes(kMaxGlbBytes) +
                             " a .glb may have (--every N writes one frame in N)");
        if (a.verbose) std::cerr << "stripview export: " << output << ": about " << megabytes(guess) << "\n";

        // The run's zoom and colour range, as render and the viewers have them.
        const QuantitySpec q = colorQuantity(info, v);
        if (q.envelope != Envelope::None)
            throw InputError("--color-by: " + quantitySpecName(info, q) + ": export writes instantaneous quantities, not envelopes");
        const RunScan run = scanRun(*source, q);
        GltfFrames frames;
        GltfOptions o;
        BodyCache bodyCache;
        FieldStyle style;
        for (size_t k : picked) {
            FrameCache cache;
            const ChainFrame f = chainFrame(*source, name, info.frameTimes[k], v, cache, scene, &run, &bodies, &bodyCache);
            frames.times.push_back(f.time);
            frames.states.push_back(f.scene.strips.states);
            const SceneBodies& b = f.scene.bodies;
            if (info.bodyCount() && !b.draw.poses.empty()) {
                frames.poses.push_back(b.draw.poses);
                if (o.bodiesShown.empty())
                    for (size_t j = 0; j < b.draw.poses.size(); ++j) o.bodiesShown.push_back(bodyShown(b, j) ? 1 : 0);
            }
            o.zoom = f.zoom;
            style = f.scene.field;
        }
        if (frames.poses.size() != frames.times.size()) frames.poses.clear();
        o.kinematics = v.kinematics;
        o.color = [style](double field) {
            const double span = style.max - style.min;
            return sampleColorMap(style.map, span > 0 ? float((field - style.min) / span) : 0.5f);
        };
        o.source = name;
        o.fieldName = q.quantity == Quantity::Field ? info.fields.at(q.field).name : quantityInfo(q.quantity).name;
        o.fieldUnit = quantityUnit(info, q);
        GltfStats stats;
        writeAtomically(output, [&](const PutBytes& put) { stats = writeGlb(info, plates, bodies, frames, o, put); });
        std::cerr << "stripview export: wrote " << output << ": " << stats.plateNodes << " plates, " << stats.bodyNodes
                  << " bodies, " << stats.frames << " frames, " << megabytes(stats.bytes)
                  << "; largest deviation from the CPU kinematics " << formatValue(stats.maxDeviation, 3) << " m, colour "
                  << formatValue(stats.maxColorDeviation, 3) << "; zoom " << formatValue(o.zoom, 6) << ", "
                  << formatFixed(msSince(start) / 1e3, 1) << " s\n";
        return kExitOk;
    });
}

}  // namespace stripview::app
