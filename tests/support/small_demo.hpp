// The demo chain at its smallest (50 links), for the tests.
#pragma once

#include "chain/demo_chain.hpp"

namespace stripview::test {

// `frames` frames over the demo's 2 s; `bodies`: its pins and pulleys too.
inline DemoParams smallDemo(int frames, bool bodies) {
    DemoParams p;
    p.links = 50;
    p.platesAcross = 2;
    p.frames = frames;
    p.pins = p.pulleys = bodies;
    return p;
}

// 50 links of `platesAcross` plates, `frames` frames over `duration` s: a run short enough to
// step through frame by frame.
inline DemoParams shortDemo(int platesAcross = 1, int frames = 9, double duration = 0.15) {
    DemoParams p;
    p.links = 50;
    p.platesAcross = platesAcross;
    p.frames = frames;
    p.duration = duration;
    return p;
}

}  // namespace stripview::test
