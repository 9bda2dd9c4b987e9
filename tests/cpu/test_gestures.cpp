// Pointer gestures and the selection (viewer/gestures.hpp): made-up event streams of a mouse
// and of fingers, in a view 200 pixels high, and what they do.
#include <gtest/gtest.h>

#include <cmath>

#include "viewer/gestures.hpp"

using namespace stripview;

namespace gestures_test {

constexpr double kH = 200;  // the view's height

PointerEvent ev(PointerEvent::Kind kind, double x, double y, int button = 0, int id = 0) {
    PointerEvent e;
    e.kind = kind;
    e.x = x;
    e.y = y;
    e.button = button;
    e.id = id;
    return e;
}
PointerEvent down(double x, double y, int button = 0) { return ev(PointerEvent::Down, x, y, button); }
PointerEvent move(double x, double y) { return ev(PointerEvent::Move, x, y); }
PointerEvent up(double x, double y) { return ev(PointerEvent::Up, x, y); }
PointerEvent finger(PointerEvent::Kind kind, int id, double x, double y) {
    PointerEvent e = ev(kind, x, y, 0, id);
    e.touch = true;
    return e;
}

// Every action of a stream, in order.
std::vector<GestureAction> run(GestureRecognizer& g, const std::vector<PointerEvent>& events) {
    std::vector<GestureAction> all;
    for (const PointerEvent& e : events)
        for (const GestureAction& a : g.feed(e, kH)) all.push_back(a);
    return all;
}

// The sum of the actions of one kind: (dx, dy) or steps.
struct Total {
    double dx = 0, dy = 0, steps = 0;
    int count = 0;
};
Total total(const std::vector<GestureAction>& actions, GestureAction::Kind kind) {
    Total t;
    for (const GestureAction& a : actions)
        if (a.kind == kind) {
            t.dx += a.dx;
            t.dy += a.dy;
            t.steps += a.steps;
            ++t.count;
        }
    return t;
}

int picks(const std::vector<GestureAction>& actions) { return total(actions, GestureAction::Pick).count; }

}  // namespace gestures_test

using namespace gestures_test;

TEST(Gestures, AClickIsAPressReleasedWithinThreeEuclideanPixels) {
    GestureRecognizer g;
    // 2 + 2 = 4 px Manhattan but 2.83 px Euclidean: a click, picked where it was pressed.
    std::vector<GestureAction> a = run(g, {down(50, 60), move(52, 62), up(52, 62)});
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].kind, GestureAction::Pick);
    EXPECT_EQ(a[0].x, 50);
    EXPECT_EQ(a[0].y, 60);
    EXPECT_FALSE(a[0].add);
    EXPECT_EQ(picks(run(g, {down(50, 60), move(53, 60), up(53, 60)})), 1);  // exactly at the slop
    // Just past it: a drag (and no pick), even when released back at the press.
    a = run(g, {down(50, 60), move(53.01, 60), move(50, 60), up(50, 60)});
    EXPECT_EQ(picks(a), 0);
    EXPECT_EQ(total(a, GestureAction::Orbit).count, 2);
}

TEST(Gestures, ALeftDragOrbitsByTheMotionFromThePressAsFractionsOfTheHeight) {
    GestureRecognizer g;
    const std::vector<GestureAction> a = run(g, {down(10, 10), move(12, 10), move(30, 20), move(110, 60), up(110, 60)});
    const Total t = total(a, GestureAction::Orbit);
    // The first move is within the slop and waits; the whole way from the press counts.
    EXPECT_EQ(t.count, 2);
    EXPECT_DOUBLE_EQ(t.dx, 100 / kH);
    EXPECT_DOUBLE_EQ(t.dy, 50 / kH);
    EXPECT_EQ(a.size(), 2u);  // nothing else: no pan, no pick
    EXPECT_FALSE(g.active());
}

TEST(Gestures, RightDragOrModifiedLeftDragPans) {
    PointerEvent shift = down(0, 0), ctrl = down(0, 0), meta = down(0, 0), alt = down(0, 0);
    shift.shift = true;
    ctrl.ctrl = true;
    meta.meta = true;
    alt.alt = true;
    for (const PointerEvent& press : {down(0, 0, 2), shift, ctrl, meta}) {
        GestureRecognizer g;
        const std::vector<GestureAction> a = run(g, {press, move(40, -20), up(40, -20)});
        const Total t = total(a, GestureAction::Pan);
        EXPECT_EQ(t.count, 1);
        EXPECT_DOUBLE_EQ(t.dx, 40 / kH);
        EXPECT_DOUBLE_EQ(t.dy, -20 / kH);
        EXPECT_EQ(a.size(), 1u);
    }
    GestureRecognizer g;  // alt changes nothing: an orbit
    EXPECT_EQ(total(run(g, {alt, move(40, -20), up(40, -20)}), GestureAction::Orbit).count, 1);
    // A right click is no pick.
    EXPECT_EQ(picks(run(g, {down(5, 5, 2), up(5, 5)})), 0);
}

TEST(Gestures, MiddleDragAndTheWheelDolly) {
    GestureRecognizer g;
    std::vector<GestureAction> a = run(g, {down(0, 100, 1), move(0, 80), up(0, 80)});  // 20 px up
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Dolly).steps, 20 / kH * kDollyStepsPerHeight);
    EXPECT_EQ(picks(a), 0);  // a middle click is no pick either
    PointerEvent wheel = ev(PointerEvent::Wheel, 5, 5);
    wheel.wheel = -1.5;
    a = run(g, {wheel});
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].kind, GestureAction::Dolly);
    EXPECT_EQ(a[0].steps, -1.5);
    // A wheel turned while dragging dollies and leaves the drag as it was.
    a = run(g, {down(0, 0), move(20, 0), wheel, move(40, 0), up(40, 0)});
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Orbit).dx, 40 / kH);
    EXPECT_EQ(total(a, GestureAction::Dolly).steps, -1.5);
}

TEST(Gestures, ShiftClickAddsAndMotionWithoutAPressDoesNothing) {
    GestureRecognizer g;
    PointerEvent press = down(7, 8);
    press.shift = true;
    std::vector<GestureAction> a = run(g, {move(1, 1), move(90, 90), press, up(7, 8)});
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].kind, GestureAction::Pick);
    EXPECT_TRUE(a[0].add);
    EXPECT_TRUE(run(g, {move(3, 3), up(3, 3)}).empty());  // hover and a release never pressed
}

TEST(Gestures, CancelEndsAContactWithoutAClick) {
    GestureRecognizer g;
    EXPECT_TRUE(run(g, {down(10, 10), ev(PointerEvent::Cancel, 10, 10)}).empty());
    EXPECT_FALSE(g.active());
    // Its press is forgotten: the next press starts afresh (a click again).
    EXPECT_EQ(picks(run(g, {down(10, 10), up(10, 10)})), 1);
    run(g, {down(0, 0), move(30, 0)});
    g.reset();
    EXPECT_TRUE(run(g, {move(60, 0), up(60, 0)}).empty());
}

TEST(Gestures, OneFingerOrbitsAndATapWithinItsSlopPicks) {
    GestureRecognizer g;
    using K = PointerEvent;
    // 5 px: past a mouse's slop, within a finger's.
    EXPECT_EQ(picks(run(g, {finger(K::Down, 7, 50, 50), finger(K::Move, 7, 54, 53), finger(K::Up, 7, 54, 53)})), 1);
    const std::vector<GestureAction> a =
        run(g, {finger(K::Down, 7, 50, 50), finger(K::Move, 7, 57, 50), finger(K::Move, 7, 90, 30), finger(K::Up, 7, 90, 30)});
    EXPECT_EQ(picks(a), 0);
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Orbit).dx, 40 / kH);
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Orbit).dy, -20 / kH);
}

TEST(Gestures, TwoFingersPinchToDollyAndDragToPan) {
    GestureRecognizer g;
    using K = PointerEvent;
    // Spread from 60 px to 120 px, one finger after the other: log(2) / log(1 / 0.9) steps closer.
    std::vector<GestureAction> a = run(g, {finger(K::Down, 1, 70, 100), finger(K::Down, 2, 130, 100),
                                           finger(K::Move, 1, 55, 100), finger(K::Move, 2, 145, 100),
                                           finger(K::Move, 1, 40, 100), finger(K::Move, 2, 160, 100)});
    EXPECT_NEAR(total(a, GestureAction::Dolly).steps, std::log(2.0) / std::log(1 / kDollyStepFactor), 1e-12);
    EXPECT_NEAR(total(a, GestureAction::Pan).dx, 0, 1e-12);  // the midpoint stayed
    EXPECT_EQ(total(a, GestureAction::Orbit).count, 0);
    // Both fingers 40 px down: a pan of the midpoint's 40 px, no dolly.
    a = run(g, {finger(K::Move, 1, 40, 140), finger(K::Move, 2, 160, 140)});
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Pan).dy, 40 / kH);
    EXPECT_NEAR(total(a, GestureAction::Dolly).steps, 0, 1e-12);
    // No tap when they lift, even where they were put down.
    EXPECT_EQ(picks(run(g, {finger(K::Up, 1, 40, 140), finger(K::Up, 2, 160, 140)})), 0);
}

TEST(Gestures, AMultiTouchSequence) {
    GestureRecognizer g;
    using K = PointerEvent;
    // One finger starts within its slop, a second joins (no tap any more), a third is held
    // but ignored, the first lifts and the second goes on orbiting from where it is.
    std::vector<GestureAction> a = run(g, {finger(K::Down, 4, 100, 100), finger(K::Move, 4, 102, 100),
                                           finger(K::Down, 9, 140, 100), finger(K::Down, 5, 10, 10),
                                           finger(K::Move, 5, 60, 60)});
    EXPECT_TRUE(a.empty());
    a = run(g, {finger(K::Move, 9, 150, 100)});  // spread 38 -> 48 px, the midpoint 5 px right
    EXPECT_NEAR(total(a, GestureAction::Dolly).steps, std::log(48.0 / 38.0) / std::log(1 / kDollyStepFactor), 1e-12);
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Pan).dx, 5 / kH);
    a = run(g, {finger(K::Up, 4, 102, 100), finger(K::Up, 5, 60, 60), finger(K::Move, 9, 170, 90)});
    EXPECT_EQ(picks(a), 0);
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Orbit).dx, 20 / kH);
    EXPECT_DOUBLE_EQ(total(a, GestureAction::Orbit).dy, -10 / kH);
    EXPECT_EQ(picks(run(g, {finger(K::Up, 9, 170, 90)})), 0);
    EXPECT_FALSE(g.active());
    // And a tap after it all picks again.
    EXPECT_EQ(picks(run(g, {finger(K::Down, 11, 20, 20), finger(K::Up, 11, 20, 20)})), 1);
}

TEST(Selection, AClickReplacesItAnAddingClickTogglesAPlate) {
    std::vector<int> s;
    clickSelection(s, 4, false);
    EXPECT_EQ(s, (std::vector<int>{4}));
    clickSelection(s, 9, true);
    clickSelection(s, 2, true);
    EXPECT_EQ(s, (std::vector<int>{4, 9, 2}));
    EXPECT_EQ(selectionPick(s), 2);  // the last added is the pick
    clickSelection(s, 9, true);      // in already: taken away
    EXPECT_EQ(s, (std::vector<int>{4, 2}));
    clickSelection(s, -1, true);     // the background, adding: unchanged
    EXPECT_EQ(s, (std::vector<int>{4, 2}));
    clickSelection(s, 2, true);
    EXPECT_EQ(selectionPick(s), 4);  // the pick goes back to the one before
    clickSelection(s, 7, false);
    EXPECT_EQ(s, (std::vector<int>{7}));
    clickSelection(s, -1, false);    // the background: none
    EXPECT_TRUE(s.empty());
    EXPECT_EQ(selectionPick(s), -1);
}

TEST(Selection, APickSetOtherwiseStartsItAfresh) {
    std::vector<int> s = {3, 5};
    followPick(s, 5);  // the selection's own pick: kept
    EXPECT_EQ(s, (std::vector<int>{3, 5}));
    followPick(s, 3);  // the chain map or `pick=3`: that plate alone
    EXPECT_EQ(s, (std::vector<int>{3}));
    followPick(s, -1);  // a new chain
    EXPECT_TRUE(s.empty());
}
