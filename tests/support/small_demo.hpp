// The demo chain at its smallest (50 links, 2 plates across: 100 plates), for CPU tests.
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

}  // namespace stripview::test
