// A demo chain whose frames become ready only when a test lets them in: the streamed source
// of the readiness tests (chain/chain.hpp, FrameSource::frameReady and requestFrame), with
// every request recorded in order.
//
//   test::GatedDemo g(test::shortDemo());                 // nothing ready
//   job.step(50);  g.releaseRequested();                   // what it asked for arrives
//   test::GatedDemo s(p, test::GatedDemo::Release::WhenAsked);  // a File slice: ready once asked
#pragma once

#include <set>
#include <vector>

#include "chain/demo_chain.hpp"
#include "support/small_demo.hpp"

namespace stripview::test {

class GatedDemo : public FrameSource {
public:
    // WhenTold: a frame is ready once released (releaseRequested, or `released` set by hand);
    // WhenAsked: as soon as it is requested (a browser's File slice, there by the next step).
    enum class Release { WhenTold, WhenAsked };
    explicit GatedDemo(DemoParams p, Release release = Release::WhenTold) : demo_(p), release_(release) {}

    const ChainInfo& info() const override { return demo_.info(); }
    bool frameReady(size_t frame) const override { return released.count(frame) > 0; }
    void requestFrame(size_t frame) override {
        requests.push_back(frame);
        if (release_ == Release::WhenAsked) released.insert(frame);
    }
    // What has been asked for and not released yet becomes ready; how many frames that was.
    size_t releaseRequested() {
        size_t n = 0;
        for (size_t k : requests) n += released.insert(k).second ? 1 : 0;
        return n;
    }
    // The frames asked for, each once.
    std::set<size_t> requested() const { return {requests.begin(), requests.end()}; }

    std::set<size_t> released;
    std::vector<size_t> requests;

protected:
    void readPlates(size_t frame, size_t field, std::vector<StripState>& out) override {
        demo_.readFrame(frame, out, field);
    }
    void readSelected(size_t frame, size_t field, const std::vector<size_t>& plates,
                      std::vector<StripState>& out) override {
        demo_.readPlateStates(frame, plates, out, field);
    }
    void readBodies(size_t frame, std::vector<BodyPose>& out) override { demo_.readBodyPoses(frame, out); }

private:
    DemoChain demo_;
    Release release_;
};

}  // namespace stripview::test
