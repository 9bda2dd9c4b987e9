// Pointer gestures and the selection of plates, the same for every front end: the native
// window (src/app/view_command.cpp) and the web page (web/main.cpp) only turn their platform's
// events into PointerEvent; this decides click against drag, orbit, pan, dolly, pinch and
// pick, and how a click changes the selection. GL-free: the CPU tests drive it with made-up
// event streams (tests/cpu/test_gestures.cpp); Viewer::pointer applies what it gives.
//
// The gestures (three.js OrbitControls, as docs/native-viewer.md lists them):
//   left drag orbits; right drag, or shift / ctrl / meta + left drag, pans; middle drag and
//   the wheel dolly; one finger orbits, two pinch (dolly) and pan by their midpoint;
//   a click (a left press released within kClickSlop of where it was pressed, every motion
//   between counting: Euclidean distance; kTapSlop for a finger) picks the plate under the
//   press: the selection becomes that plate alone (none on the background); with shift, ctrl or
//   meta it adds the plate, or takes it away when it was in (the same modifiers that make a
//   left drag pan: "modified left" is one thing). Once a press moved past the slop it is a
//   drag for good, and the motion from the press on counts (no jump lost). A second finger
//   turns a one-finger gesture into a pinch (no tap afterwards); a third is held but ignored.
//   Cancel ends a contact without a click; alt changes nothing.
//
// How to use:
//   GestureRecognizer g;
//   for (const GestureAction& a : g.feed(event, viewHeight)) ...;   // orbit/pan/dolly/pick
//   std::vector<int> selection;
//   clickSelection(selection, plateUnderThePress, a.add);            // a Pick's plate
//   followPick(selection, viewer.settings().picked);                 // a pick set otherwise
//   int pick = selectionPick(selection);                             // the last one, or -1
#pragma once

#include <vector>

namespace stripview {

// One raw pointer event, in view pixels from the top left (any unit: the view's size in the
// same one is what feed() is given; the web page passes CSS pixels, the window its pixels).
struct PointerEvent {
    enum Kind { Down, Move, Up, Cancel, Wheel } kind = Move;
    int id = 0;              // the contact: 0 the mouse, a touch's identifier
    bool touch = false;      // a finger (kTapSlop)
    double x = 0, y = 0;
    int button = 0;          // Down: 0 left (and a finger), 1 middle, 2 right (DOM MouseEvent.button)
    bool shift = false, ctrl = false, alt = false, meta = false;
    double wheel = 0;        // Wheel: dolly steps, > 0 closer (a mouse wheel's notch is 1)
};

struct GestureAction {
    enum Kind { Orbit, Pan, Dolly, Pick } kind = Orbit;
    double dx = 0, dy = 0;   // Orbit, Pan: fractions of the view height (Viewer::orbit, pan)
    double steps = 0;        // Dolly: > 0 closer (Viewer::dolly)
    double x = 0, y = 0;     // Pick: where the click was pressed, view pixels
    bool add = false;        // Pick: add to or take from the selection (shift, ctrl, meta)
};

// A click moves at most this far from its press (Euclidean, view pixels): a hand on a mouse
// jitters a pixel or two while clicking; a finger's contact point wanders about twice as far.
constexpr double kClickSlop = 3;
constexpr double kTapSlop = 6;
// A middle drag over the whole view height dollies this many steps (down: away).
constexpr double kDollyStepsPerHeight = 10;
// One dolly step scales the distance by 0.9 (render/camera.hpp orbitDolly): a pinch dollies
// log(spread now / spread before) / log(1 / 0.9) steps, so the chain follows the fingers.
constexpr double kDollyStepFactor = 0.9;

class GestureRecognizer {
public:
    // What the event does; viewHeight in the events' unit (<= 0: motion does nothing).
    std::vector<GestureAction> feed(const PointerEvent& e, double viewHeight);
    void reset();                                  // forget every contact (a lost window)
    bool active() const { return !contacts_.empty(); }

private:
    struct Contact {
        int id = 0;
        double downX = 0, downY = 0;
        double x = 0, y = 0;          // where it was last seen
        double fromX = 0, fromY = 0;  // where its motion was last applied (one contact)
    };
    enum Mode { None, Orbit, Pan, Dolly, Pinch };
    std::vector<Contact> contacts_;  // pressed, in the order of their presses
    Mode mode_ = None;
    bool click_ = false;             // the gesture can still end as a click
    bool add_ = false;               // its press had shift, ctrl or meta
    double slop_ = kClickSlop;

    Contact* find(int id);
    void move(Contact& c, double x, double y, double h, std::vector<GestureAction>& out);
    void pinch(Contact& c, double x, double y, double h, std::vector<GestureAction>& out);
    void release(int id, bool cancelled, std::vector<GestureAction>& out);
};

// A click on `plate` (-1: the background): a plain click makes the selection that plate alone
// (none on the background); an adding one takes the plate in at the end, or out where it was
// in, and leaves the selection as it is on the background.
void clickSelection(std::vector<int>& selection, int plate, bool add);
// A pick set some other way (the `pick` setting, the chain map, a new chain): the selection
// stays when its last plate is that pick, else it becomes the pick alone (none for -1).
void followPick(std::vector<int>& selection, int picked);
// The selection's pick: its last plate, -1 when empty.
int selectionPick(const std::vector<int>& selection);

}  // namespace stripview
