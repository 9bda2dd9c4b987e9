// The viewer's GL-free model (viewer/viewer_model.hpp), driven as a front end drives the
// viewer, without any GL context: playback, the change set, orbit and the camera in a state,
// the tracking camera, selection, settings round trip and two compared runs sharing one zoom
// and one colour range. The drawer's side is tests/gl (test_viewer*.cpp, test_one_picture.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "chain/demo_chain.hpp"
#include "core/prepared_strips.hpp"
#include "core/strip.hpp"
#include "render/culling.hpp"
#include "support/small_demo.hpp"
#include "viewer/scene.hpp"
#include "viewer/viewer_model.hpp"

using namespace stripview;

namespace viewer_model_test {

constexpr int kW = 320, kH = 200;

std::unique_ptr<FrameSource> smallRun(double tension = 1500) {
    DemoParams p = stripview::test::smallDemo(12, true);
    p.duration = 0.2;
    p.tightTension = tension;
    return std::make_unique<DemoChain>(p);
}

class ViewerModelTest : public ::testing::Test {
protected:
    ViewerModel m;
    void SetUp() override { m.open(smallRun(), "small demo"); }
    // The midpoint of plate i's chord as drawn.
    glm::dvec3 midpoint(int i) const {
        const Scene& s = m.frame().scene;
        const double l = s.meshes.at(s.strips.meshOfStrip[size_t(i)]).l;
        return prepareStrip(s.strips.states[size_t(i)], l, m.frame().zoom).M;
    }
};

}  // namespace viewer_model_test

using namespace viewer_model_test;

TEST_F(ViewerModelTest, OpeningAskForMeshesAndAPicture) {
    const unsigned c = m.takeChanges();
    EXPECT_TRUE(c & ViewerModel::kRenderers);
    EXPECT_TRUE(c & ViewerModel::kPicture);
    EXPECT_EQ(m.takeChanges(), unsigned(ViewerModel::kPicture));  // the picture stays owed until drawn
    ASSERT_TRUE(m.prepare(kW, kH));
    m.drawn();
    EXPECT_EQ(m.takeChanges(), 0u);
}

TEST_F(ViewerModelTest, TheChangeSetSaysWhatToRedo) {
    ASSERT_TRUE(m.prepare(kW, kH));
    m.takeChanges();
    m.drawn();
    m.set("zoom", "50");
    EXPECT_EQ(m.takeChanges(), unsigned(ViewerModel::kPicture | ViewerModel::kLevels));
    m.drawn();
    m.set("tess", "coarse");  // other meshes: the renderers take them
    EXPECT_TRUE(m.takeChanges() & ViewerModel::kRenderers);
    m.drawn();
    m.set("time", "0.1");     // a time scrub is a frame while moving
    EXPECT_TRUE(m.moving());
    EXPECT_THROW(m.set("zoom", "big"), InputError);  // refused: nothing changes
    EXPECT_EQ(m.settings().view.zoom, 50);
}

TEST_F(ViewerModelTest, PlaybackStepsTheTimeAndStopsWithoutLoop) {
    m.set("loop", "0");
    m.command(Command::Play);
    EXPECT_TRUE(m.playing());
    EXPECT_FALSE(m.advance(10.0));  // the first tick only starts the clock
    EXPECT_TRUE(m.advance(10.05));
    EXPECT_NEAR(m.settings().time, 0.05, 1e-12);
    EXPECT_TRUE(m.takeChanges() & ViewerModel::kLevels);
    m.set("speed", "2");
    m.advance(10.1);
    EXPECT_NEAR(m.settings().time, 0.15, 1e-12);
    m.advance(20.0);  // past the end: the last frame, stopped
    EXPECT_DOUBLE_EQ(m.settings().time, m.info().frameTimes.back());
    EXPECT_FALSE(m.playing());
    m.command(Command::First);
    EXPECT_DOUBLE_EQ(m.settings().time, m.info().frameTimes.front());
}

TEST_F(ViewerModelTest, AnOrbitKeepsTheDistanceAndTravelsInTheState) {
    ASSERT_TRUE(m.prepare(kW, kH));
    const Camera before = m.camera();
    m.orbit(0.1, 0.05);
    const Camera after = m.camera();
    EXPECT_GT(glm::length(after.eye - before.eye), 1e-6);
    EXPECT_NEAR(glm::length(after.eye - after.target), glm::length(before.eye - before.target), 1e-9);
    EXPECT_TRUE(m.moving());
    // The state carries the camera: another model opened with it shows the same view.
    ViewerModel other;
    other.open(smallRun(), "small demo");
    EXPECT_EQ(other.setState(m.state()), "");
    ASSERT_TRUE(other.prepare(kW, kH));
    EXPECT_NEAR(glm::length(other.camera().eye - after.eye), 0, 1e-12);
    EXPECT_NEAR(glm::length(other.camera().target - after.target), 0, 1e-12);
}

TEST_F(ViewerModelTest, TheTrackingCameraFollowsThePlate) {
    m.setState("track=5&follow=position&time=0");
    ASSERT_TRUE(m.prepare(kW, kH));
    const glm::dvec3 offset0 = m.camera().eye - midpoint(5);
    m.set("time", "0.1");
    ASSERT_TRUE(m.prepare(kW, kH));
    const glm::dvec3 offset1 = m.camera().eye - midpoint(5);
    EXPECT_NEAR(glm::length(offset1 - offset0), 0, 1e-9) << "the eye keeps its place relative to the plate";
    m.set("track", "-1");  // no plate: the camera stays where it is drawn now
    ASSERT_TRUE(m.prepare(kW, kH));
    const Camera held = m.camera();
    m.set("time", "0.15");
    ASSERT_TRUE(m.prepare(kW, kH));
    EXPECT_NEAR(glm::length(m.camera().eye - held.eye), 0, 1e-12);
    EXPECT_THROW(m.set("track", "100000"), InputError);  // past the last plate
}

// One frame prepares each drawn plate once per layer (core/prepared_strips.hpp), for the fit,
// the tracking camera and the draws alike: nothing computed again per reader.
TEST_F(ViewerModelTest, AFramePreparesEachPlateOncePerLayer) {
    m.setState("track=5&overlay=1&time=0.05");
    const unsigned long long before = prepareStripCalls();
    ASSERT_TRUE(m.prepare(kW, kH));  // the frame, the fit, the tracked plate's pose
    const Scene& s = m.frame().scene;
    ASSERT_EQ(s.layers.size(), 2u);  // deformed + the rest shape
    ASSERT_TRUE(scenePrepared(s));
    size_t drawn = 0;
    for (size_t i = 0; i < s.strips.states.size(); ++i) drawn += s.strips.visible.empty() || s.strips.visible[i];
    ASSERT_GT(drawn, 0u);
    EXPECT_EQ(prepareStripCalls() - before, drawn * s.layers.size());
    for (size_t i = 0; i < s.strips.states.size(); ++i) {
        if (!s.prepared[0].valid[i]) continue;
        const double l = s.meshes.at(s.strips.meshOfStrip[i]).l;
        const StripFrame<double> f = prepareStrip(s.strips.states[i], l, m.frame().zoom);
        EXPECT_EQ(s.prepared[0].frames[i].M, f.M) << "plate " << i;
        EXPECT_EQ(s.prepared[0].frames[i].chord.L, f.chord.L) << "plate " << i;
        EXPECT_EQ(s.prepared[1].frames[i].chord.L, l) << "the rest shape at zoom 0, plate " << i;
    }
}

// The frames refer to the meshes the run holds (RunMeshes, SharedList): a new frame, the
// compared run's and its ghost copy none; another tessellation gives the run other meshes.
TEST(ViewerModel, FramesReferToTheRunsMeshesAndCopyNone) {
    ViewerModel m;
    m.open(smallRun(1500), "a");
    ASSERT_TRUE(m.prepare(kW, kH));
    const std::vector<SceneMesh>* plates = &m.frame().scene.meshes.list();
    const std::vector<Mesh>* bodies = &m.frame().scene.bodies.meshes.list();
    ASSERT_FALSE(plates->empty());
    ASSERT_FALSE(bodies->empty());
    m.set("time", "0.1");
    ASSERT_TRUE(m.prepare(kW, kH));
    EXPECT_EQ(&m.frame().scene.meshes.list(), plates) << "the next frame holds the same plate meshes";
    EXPECT_EQ(&m.frame().scene.bodies.meshes.list(), bodies);
    m.openCompare(smallRun(3000), "b");
    for (const char* layout : {"side", "overlay"}) {
        m.set("layout", layout);
        ASSERT_TRUE(m.prepare(kW, kH));
        EXPECT_EQ(&m.frame().scene.meshes.list(), plates) << layout;
        EXPECT_TRUE(m.compareFrame().scene.meshes.sameAs(m.frame().scene.meshes)) << layout << ": B draws A's";
    }
    m.set("layout", "side");
    ASSERT_TRUE(m.prepare(kW, kH));
    EXPECT_EQ(m.compareFrame().scene.bodies.meshes.size(), m.frame().scene.bodies.meshes.size());
    EXPECT_FALSE(m.compareFrame().scene.bodies.meshes.sameAs(m.frame().scene.bodies.meshes)) << "B's own bodies";
    const std::vector<Mesh>* bodiesOfB = &m.compareFrame().scene.bodies.meshes.list();
    m.set("time", "0.05");
    ASSERT_TRUE(m.prepare(kW, kH));
    EXPECT_EQ(&m.compareFrame().scene.bodies.meshes.list(), bodiesOfB) << "held by B's run, not made per frame";
    m.set("tess", "coarse");
    ASSERT_TRUE(m.prepare(kW, kH));
    EXPECT_NE(&m.frame().scene.meshes.list(), plates) << "other meshes for another tessellation";
    EXPECT_TRUE(m.compareFrame().scene.meshes.sameAs(m.frame().scene.meshes));
    const Scene& now = m.frame().scene;
    ASSERT_EQ(now.extents.size(), now.meshes.size());  // measured once with them, for prepareScene
    for (size_t k = 0; k < now.meshes.size(); ++k) {
        const MeshExtent e = meshExtent(now.meshes[k].mesh, now.meshes[k].l);
        EXPECT_EQ(now.extents[k].sectionRadius, e.sectionRadius);
        EXPECT_EQ(now.extents[k].overhang, e.overhang);
    }
    EXPECT_EQ(now.meshes.at(now.strips.meshOfStrip[0]).mesh.vertexCount(),
              m.meshes().at(m.info().plateType[0]).mesh.vertexCount());
}

TEST_F(ViewerModelTest, SelectionIsThePickSetting) {
    ASSERT_TRUE(m.prepare(kW, kH));
    m.select(12);
    EXPECT_EQ(m.settings().picked, 12);
    EXPECT_EQ(m.frame().scene.highlights, std::vector<int>{12});
    EXPECT_NE(m.state().find("pick=12"), std::string::npos);
    m.select(100000);  // past the last plate: none
    EXPECT_EQ(m.settings().picked, -1);
    EXPECT_EQ(m.state().find("pick="), std::string::npos);
    m.selectPlates({3, 12, 3});  // each plate once, every one highlighted, the last the pick
    EXPECT_EQ(m.frame().scene.highlights, (std::vector<int>{3, 12}));
    EXPECT_EQ(m.settings().picked, 12);
    ASSERT_TRUE(m.prepare(kW, kH));
    EXPECT_EQ(m.frame().scene.highlights, (std::vector<int>{3, 12}));
}

TEST(ViewerModel, SettingsReadBackThroughTheModel) {
    ViewerModel m;
    m.open(smallRun(), "small demo");
    const std::string text = "zoom=40&time=0.05&mode=simplified&rigid=0&overlay=1&normal=rotated&field=1"
                             "&map=coolwarm&range=frame&view=top&speed=2&loop=0&tess=coarse&pins=0"
                             "&pulleys=opaque&lod=fine&pick=3&chainmap=1&layout=overlay&legend=0";
    EXPECT_EQ(m.setState(text), "");
    EXPECT_EQ(formatSettings(m.settings()), text);
    EXPECT_EQ(m.state(), text);  // a preset view is fitted: no cam until one is set
}

TEST(ViewerModel, ComparedRunsShareOneZoomAndOneColourRange) {
    ViewerModel m;
    m.open(smallRun(1500), "a");
    m.openCompare(smallRun(3000), "b");  // twice the tension: B's stresses are larger
    m.finishScan();
    ASSERT_TRUE(m.prepare(kW / 2, kH));
    EXPECT_EQ(m.layout(), CompareLayout::Side);
    const ChainFrame &a = m.frame(), &b = m.compareFrame();
    EXPECT_EQ(a.zoom, b.zoom);
    EXPECT_EQ(a.fieldRange.min, b.fieldRange.min);
    EXPECT_EQ(a.fieldRange.max, b.fieldRange.max);
    // A alone ranges over less: the shared range is B's larger one, so B does not saturate.
    ViewerModel alone;
    alone.open(smallRun(1500), "a");
    alone.finishScan();
    ASSERT_TRUE(alone.prepare(kW / 2, kH));
    EXPECT_GT(a.fieldRange.max, alone.frame().fieldRange.max * 1.2);
    EXPECT_EQ(a.legend.lines.front(), "A: a");
    EXPECT_EQ(b.legend.lines.front(), "B: b");

    m.set("colorby", "diff:stress");
    EXPECT_EQ(m.layout(), CompareLayout::Single);
    ASSERT_TRUE(m.prepare(kW, kH));
    EXPECT_GT(m.largestDifference(), 0);
    m.setState("colorby=stress&layout=overlay");
    EXPECT_EQ(m.layout(), CompareLayout::Overlay);
    ASSERT_TRUE(m.prepare(kW, kH));
    ASSERT_EQ(m.compareFrame().scene.layers.size(), 1u);  // B as one ghost layer
    EXPECT_FALSE(m.compareFrame().scene.layers[0].style.fieldColors);
}

// The selection is the model's (the gestures' clicks land here, viewer/gestures.hpp).
TEST_F(ViewerModelTest, ClicksBuildTheSelectionAndItsLastIsThePick) {
    ASSERT_TRUE(m.prepare(kW, kH));
    m.clickSelect(3, false);
    m.clickSelect(5, true);
    EXPECT_EQ(m.selection(), (std::vector<int>{3, 5}));
    EXPECT_EQ(m.settings().picked, 5);
    m.clickSelect(5, true);  // in again: out
    EXPECT_EQ(m.selection(), (std::vector<int>{3}));
    EXPECT_EQ(m.settings().picked, 3);
    m.set("pick", "7");      // a pick set otherwise: that plate alone
    EXPECT_EQ(m.selection(), (std::vector<int>{7}));
    m.clickSelect(-1, true);  // an adding click on the background: unchanged
    EXPECT_EQ(m.selection(), (std::vector<int>{7}));
    m.clickSelect(-1, false);  // a plain one: none
    EXPECT_TRUE(m.selection().empty());
    EXPECT_EQ(m.settings().picked, -1);
    m.selectPlates({4, 4, 100000, 9});
    EXPECT_EQ(m.selection(), (std::vector<int>{4, 9}));
}

// A box a front end covers (the page's HTML legend, Viewer::reserve) refits a camera that is
// still the fit, beside the box; an orbited camera stays where it is.
TEST(ViewerModelReserve, ABoxRefitsTheFittedCameraBesideItAndLeavesAnOrbitedOne) {
    ViewerModel m;
    m.setState("legend=0");
    m.open(viewer_model_test::smallRun(), "demo");
    m.finishScan();
    ASSERT_TRUE(m.prepare(640, 360));
    const Camera whole = m.camera();
    m.setReserved({{320, 0, 640, 360}});  // the right half
    EXPECT_TRUE(m.pictureOwed());
    ASSERT_TRUE(m.prepare(640, 360));
    const Camera beside = m.camera();
    EXPECT_NE(beside.eye, whole.eye);
    for (const glm::dvec3& p : sceneFitPoints(m.frame().scene)) {
        glm::dvec2 at;
        ASSERT_TRUE(projectToPicture(beside, 640.0 / 360, p, at));
        EXPECT_LT(at.x * 640, 320) << "a point of the model under the reserved box";
    }
    m.orbit(0.1, 0);
    ASSERT_TRUE(m.prepare(640, 360));
    const Camera orbited = m.camera();
    m.setReserved({});
    ASSERT_TRUE(m.prepare(640, 360));
    EXPECT_EQ(m.camera().eye, orbited.eye);
}
