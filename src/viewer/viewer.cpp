#include "viewer/viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "chain/body_mesh.hpp"
#include "io/number_format.hpp"
#include "image/colormap.hpp"
#include "image/legend.hpp"
#include "render/render_target.hpp"
#include "viewer/drawer.hpp"
#include "viewer/playback.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer_model.hpp"

namespace stripview {

Image readTarget(const DrawTarget& target) { return readFramebuffer(target.framebuffer, target.width, target.height); }

Viewer::Viewer(GetProc getProc, const ViewerOptions& options)
    : model_(std::make_unique<ViewerModel>()), drawer_(std::make_unique<Drawer>(*model_, getProc, options)) {}

Viewer::~Viewer() = default;

// --- the model, and the drawer told of its changes ---------------------------------------

void Viewer::open(std::unique_ptr<FrameSource> source, const std::string& name) {
    model_->open(std::move(source), name);
    drawer_->opened();
    drawer_->takeChanges();
}

void Viewer::openCompare(std::unique_ptr<FrameSource> b, const std::string& name) {
    model_->openCompare(std::move(b), name);
    drawer_->takeChanges();
}

void Viewer::closeCompare() {
    model_->closeCompare();
    drawer_->takeChanges();
}

void Viewer::set(const std::string& key, const std::string& value) {
    model_->set(key, value);
    drawer_->takeChanges();
}

std::string Viewer::setState(const std::string& state) {
    const std::string problems = model_->setState(state);
    drawer_->takeChanges();
    return problems;
}

void Viewer::command(Command c) {
    model_->command(c);
    drawer_->takeChanges();
}

bool Viewer::hasSource() const { return model_->hasSource(); }
bool Viewer::comparing() const { return model_->comparing(); }
const ChainInfo& Viewer::info() const { return model_->info(); }
FrameSource& Viewer::frameSource() { return model_->frameSource(); }
size_t Viewer::opens() const { return model_->opens(); }
FrameSource* Viewer::compareSource() { return model_->compareSource(); }
size_t Viewer::compares() const { return model_->compares(); }
std::string Viewer::state() const { return model_->state(); }
std::string Viewer::settingsTable() { return settingsJson(); }
const ViewSettings& Viewer::settings() const { return model_->settings(); }
Camera Viewer::viewCamera() const { return model_->camera(); }
void Viewer::orbit(double dx, double dy) { model_->orbit(dx, dy); }
void Viewer::pan(double dx, double dy) { model_->pan(dx, dy); }
void Viewer::dolly(double steps) { model_->dolly(steps); }
void Viewer::finishScan() { model_->finishScan(); }
void Viewer::scanOnlyWhenUsed(bool on) { model_->scanOnlyWhenUsed(on); }
FieldRange Viewer::scannedRange() const { return model_->scannedRange(); }
bool Viewer::pictureUsesScan() const { return model_->pictureUsesScan(); }
size_t Viewer::follow() {
    const size_t added = model_->follow();
    if (added) model_->finishScan();  // native front ends: the new frames' range at once
    return added;
}
void Viewer::dataArrived() { model_->dataArrived(); }
bool Viewer::readyAt(double time) { return model_->readyAt(time); }
Legend Viewer::legend() const { return model_->haveFrame() ? model_->frame().legend : Legend{}; }
const std::vector<int>& Viewer::selection() const { return model_->selection(); }
void Viewer::select(const std::vector<int>& plates) { model_->selectPlates(plates); }
void Viewer::reserve(const std::vector<LegendBox>& boxes) { model_->setReserved(boxes); }

// --- drawing: the drawer's -----------------------------------------------------------------

bool Viewer::tick(double now, const DrawTarget& target) { return drawer_->tick(now, target); }
void Viewer::redraw(const DrawTarget& target, double now) { drawer_->redraw(target, now); }
void Viewer::drawAtRest(const DrawTarget& target) { drawer_->drawAtRest(target); }
void Viewer::contextLost() { drawer_->contextLost(); }
void Viewer::contextRestored(GetProc getProc) { drawer_->contextRestored(getProc); }

Image Viewer::screenshot(int width, int height, bool transparent, bool overlays, ShotFit fit) {
    return drawer_->screenshot(width, height, transparent, overlays, fit);
}

std::vector<uint8_t> Viewer::screenshotPng(int width, int height, bool transparent, bool overlays, ShotFit fit) {
    return encodePng(screenshot(width, height, transparent, overlays, fit));
}

int Viewer::pick(int x, int y) {
    const int plate = drawer_->plateAt(x, y);
    if (plate == Drawer::kNoPick) return -1;  // nothing drawn there: the selection stays
    model_->select(plate);
    return model_->settings().picked;
}

// --- status ------------------------------------------------------------------------------

namespace {

// `s` as drawn: its field numbers are those of the quantity shown (showQuantity).
PickedPlate pickedPlate(const ChainInfo& ci, const StripState& s, int plate, const QuantitySpec& shown) {
    PickedPlate p;
    const PlateType& type = ci.types.at(ci.plateType.at(size_t(plate)));
    p.plate = plate;
    p.type = type.name;
    p.pitch = type.pitch;
    p.strain = glm::length(s.B - s.A) / type.pitch - 1;
    p.twist = s.phi1 - s.phi0;
    p.phi0 = s.phi0;
    p.phi1 = s.phi1;
    p.du0 = s.du0;
    p.du1 = s.du1;
    p.f0 = s.f0;
    p.f1 = s.f1;
    p.field = shown.quantity == Quantity::Field ? ci.fields.at(shown.field).name : quantityInfo(shown.quantity).name;
    p.unit = quantityUnit(ci, shown);
    p.midpoint = (s.A + s.B) * 0.5;
    p.valid = isFinite(s);
    return p;
}

}  // namespace

ViewerStatus Viewer::status() const {
    ViewerStatus st;
    drawer_->status(st);
    st.error = model_->error();
    st.playing = model_->playing();
    st.loop = model_->settings().loop;
    st.speed = model_->settings().speed;
    st.autoZoom = model_->settings().view.autoZoom;
    st.range = model_->settings().view.range;
    if (!model_->hasSource()) return st;
    const ChainInfo& ci = model_->info();
    try {  // the range drawn: auto resolved for the quantity shown
        st.range = effectiveRange(model_->settings().view, colorQuantity(ci, model_->settings().view));
    } catch (const InputError&) {
    }
    const std::vector<double>& t = ci.frameTimes;
    st.source = model_->sourceName();
    st.plates = ci.plateCount();
    st.types = ci.types.size();
    st.frames = ci.frameCount();
    st.t0 = t.front();
    st.t1 = t.back();
    st.time = model_->settings().time;
    st.frame = frameAtOrAfter(t, model_->settings().time);
    st.zoom = model_->haveFrame() ? model_->frame().zoom : model_->settings().view.zoom;
    st.scanned = model_->scannedFrames();
    st.scanDone = model_->scanDone();
    st.waiting = model_->waiting();
    if (model_->comparing()) {
        st.compare = model_->compareName();
        st.compareLayout = compareLayoutName(model_->layout());
        st.largestDifference = model_->largestDifference();
    }
    if (!model_->haveFrame()) return st;
    st.warnings = model_->frame().warnings;
    st.fieldRange = model_->frame().fieldRange;
    if (model_->settings().view.fieldColors || !model_->frame().legend.bodies.title.empty())
        st.legend = model_->frame().legend;
    const int p = model_->settings().picked;
    st.selection = selection();
    if (p >= 0 && size_t(p) < model_->frame().scene.strips.states.size())
        st.picked = pickedPlate(ci, model_->frame().scene.strips.states[size_t(p)], p, colorQuantity(ci, model_->shownView(model_->settings().view)));
    st.bodies = ci.bodyCount();
    if (ci.bodiesHaveField && ci.bodyCount() > 0) st.bodyField = bodyFieldTitle(ci);
    const int body = drawer_->pickedBody();
    if (body >= 0 && size_t(body) < ci.bodyCount()) {
        const BodyType& t = ci.bodyTypes.at(ci.bodyType[size_t(body)]);
        st.pickedBody = body;
        st.pickedBodyType = t.name;
        st.pickedBodyKind = bodyKindName(t.kind);
    }
    const QuantitySpec shown = colorQuantity(ci, model_->shownView(model_->settings().view));
    const bool difference = model_->comparing() && model_->settings().view.colorBy.rfind("diff:", 0) == 0;
    st.colorBy = (difference ? "diff:" : "") + quantitySpecName(ci, shown);
    st.fields.push_back(ci.fields.at(shown.field).name);
    for (size_t i = 0; i < ci.fieldCount(); ++i)
        if (i != shown.field) st.fields.push_back(ci.fields[i].name);
    st.colorOptions = quantityChoices(ci, true);  // envelopes too: colour by max:strain
    return st;
}

std::string describePick(const PickedPlate& p) {
    const std::string plate = "plate " + std::to_string(p.plate);
    if (!p.valid) return plate + ": no valid state in this frame";
    const auto v3 = [](double v) { return formatValue(v, 3); };
    std::string s = plate + " (" + p.type + "): strain " + v3(p.strain) + ", twist " + v3(p.twist) + " rad, slopes " +
                    v3(p.du0) + " " + v3(p.du1) + ", " + p.field + " " + formatValue(p.f0) + ".." + formatValue(p.f1) +
                    " " + p.unit;
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

namespace {

// The legend's colour map as a CSS gradient, for the page's HTML legend.
std::string cssGradient(ColorMap map) {
    std::string gradient = "linear-gradient(to right";
    for (int i = 0; i <= 10; ++i) {
        const glm::vec3 c = sampleColorMap(map, float(i) / 10.0f);
        char stop[64];
        std::snprintf(stop, sizeof stop, ", rgb(%d, %d, %d) %d%%", int(std::lround(c.r * 255)),
                      int(std::lround(c.g * 255)), int(std::lround(c.b * 255)), i * 10);
        gradient += stop;
    }
    return gradient + ")";
}

nlohmann::json pickJson(const PickedPlate& p, double time) {
    return {{"plate", p.plate}, {"type", p.type}, {"pitch", p.pitch}, {"time", time}, {"strain", p.strain},
            {"twist", p.twist}, {"phi0", p.phi0}, {"phi1", p.phi1}, {"du0", p.du0}, {"du1", p.du1},
            {"f0", p.f0}, {"f1", p.f1}, {"field", p.field}, {"unit", p.unit},
            {"midpoint", {p.midpoint.x, p.midpoint.y, p.midpoint.z}}, {"valid", p.valid}};
}

}  // namespace

std::string statusJson(const ViewerStatus& s) {
    using nlohmann::json;
    json j;
    j["source"] = s.source;
    j["plates"] = s.plates;
    j["types"] = s.types;
    j["frames"] = s.frames;
    j["t0"] = s.t0;
    j["t1"] = s.t1;
    j["time"] = s.time;
    j["frame"] = s.frame;
    j["playing"] = s.playing;
    j["loop"] = s.loop;
    j["speed"] = s.speed;
    j["zoom"] = s.zoom;
    j["autoZoom"] = s.autoZoom;
    j["scan"] = {{"done", s.scanDone}, {"frames", s.scanned}};
    j["waiting"] = s.waiting;
    j["dirty"] = s.dirty;  // a change not drawn yet, or the frame at rest still owed
    j["antialias"] = {{"mode", s.antialias}, {"last", s.antialiased}, {"surfaceSamples", s.surfaceSamples}};
    j["lod"] = {{"mode", s.levelOfDetail}, {"coarse", s.coarseFrame}};
    j["lost"] = s.lost;
    j["restores"] = s.restores;
    j["error"] = s.error;
    j["warnings"] = s.warnings;
    j["width"] = s.width;
    j["height"] = s.height;
    j["stats"] = {{"drawCalls", s.stats.drawCalls}, {"strips", s.stats.strips}, {"bodies", s.stats.bodies},
                  {"culled", s.stats.culled}, {"coarser", s.stats.coarser}, {"oneSided", s.stats.oneSided},
                  {"vertices", s.stats.vertices},
                  {"ms", s.drawMs}, {"frames", s.framesDrawn}, {"fps", s.framesPerSecond}};
    j["batching"] = s.batching;
    j["batchSize"] = s.batchSize;
    j["instanced"] = s.instanced;
    j["context"] = s.context;
    j["maxVertexUniformVectors"] = s.maxVertexUniformVectors;
    // A colour bar for the page's HTML legend: its title with the ticks' power of ten, the
    // labels and their places along it (0 at min .. 1 at max), its map as a CSS gradient.
    const auto bar = [&](const Legend& l) {
        const AxisTicks t = legendTicks(l);
        std::vector<double> at;
        for (double v : t.values) at.push_back(legendFraction(l, v));
        return json{{"title", scaledTitle(l.title, t.exponent)}, {"map", colorMapName(l.map)}, {"min", l.min},
                    {"max", l.max}, {"ticks", t.labels}, {"values", t.values}, {"at", at},
                    {"exponent", t.exponent}, {"gradient", cssGradient(l.map)}, {"range", rangeModeName(s.range)}};
    };
    j["legend"] = s.legend && !s.legend->title.empty() ? bar(*s.legend) : json(nullptr);
    // The bodies' bar (settings `bodyfield`): their field's range, the same range mode.
    j["bodyLegend"] = s.legend && !s.legend->bodies.title.empty() ? bar(bodyBarLegend(*s.legend)) : json(nullptr);
    j["picked"] = s.picked ? pickJson(*s.picked, s.time) : json(nullptr);
    j["selection"] = s.selection;
    j["bodies"] = s.bodies;
    j["bodyField"] = s.bodyField.empty() ? json(nullptr) : json(s.bodyField);
    j["fields"] = s.fields;
    j["colorBy"] = s.colorBy;
    j["compare"] = s.compare;
    j["compareLayout"] = s.compareLayout;
    j["colorOptions"] = json::array();
    for (const auto& [name, title] : s.colorOptions) j["colorOptions"].push_back({{"value", name}, {"label", title}});
    j["pickedBody"] = s.pickedBody < 0 ? json(nullptr)
                                       : json{{"body", s.pickedBody}, {"type", s.pickedBodyType}, {"kind", s.pickedBodyKind}};
    return j.dump();
}

// --- pointer gestures and the selection (viewer/gestures.hpp) ------------------------------

bool Viewer::pointer(const PointerEvent& e, double viewWidth, double viewHeight) {
    bool clicked = false;
    for (const GestureAction& a : gestures_.feed(e, viewHeight)) {
        switch (a.kind) {
            case GestureAction::Orbit: orbit(a.dx, a.dy); break;
            case GestureAction::Pan: pan(a.dx, a.dy); break;
            case GestureAction::Dolly: dolly(a.steps); break;
            case GestureAction::Pick: {
                if (viewWidth <= 0 || viewHeight <= 0) break;
                // The view's pixels to the last draw's (a canvas drawn at devicePixelRatio).
                const int plate = drawer_->plateAt(int(a.x * drawer_->width() / viewWidth), int(a.y * drawer_->height() / viewHeight));
                if (plate != Drawer::kNoPick) model_->clickSelect(plate, a.add);
                clicked = true;
                break;
            }
        }
    }
    return clicked;
}

}  // namespace stripview
