#include "viewer/gestures.hpp"

#include <algorithm>
#include <cmath>

namespace stripview {

GestureRecognizer::Contact* GestureRecognizer::find(int id) {
    for (Contact& c : contacts_)
        if (c.id == id) return &c;
    return nullptr;
}

void GestureRecognizer::reset() {
    contacts_.clear();
    mode_ = None;
    click_ = false;
}

std::vector<GestureAction> GestureRecognizer::feed(const PointerEvent& e, double h) {
    std::vector<GestureAction> out;
    switch (e.kind) {
        case PointerEvent::Wheel:
            if (e.wheel != 0) out.push_back({GestureAction::Dolly, 0, 0, e.wheel});
            break;
        case PointerEvent::Down: {
            if (find(e.id)) break;  // a second button of the same mouse: the first press rules
            contacts_.push_back({e.id, e.x, e.y, e.x, e.y, e.x, e.y});
            if (contacts_.size() == 2) {
                mode_ = Pinch;
                click_ = false;
            } else if (contacts_.size() == 1) {
                const bool modified = e.shift || e.ctrl || e.meta;
                mode_ = e.button == 1 ? Dolly : e.button == 2 || (e.button == 0 && modified) ? Pan
                        : e.button == 0                            ? Orbit
                                                                   : None;
                click_ = e.button == 0;
                add_ = modified;
                slop_ = e.touch ? kTapSlop : kClickSlop;
            }
            break;
        }
        case PointerEvent::Move:
            if (Contact* c = find(e.id)) {
                if (mode_ == Pinch) pinch(*c, e.x, e.y, h, out);
                else move(*c, e.x, e.y, h, out);
            }
            break;
        case PointerEvent::Up:
        case PointerEvent::Cancel: release(e.id, e.kind == PointerEvent::Cancel, out); break;
    }
    return out;
}

// One contact: nothing within the slop of a press that can still be a click; past it, the
// motion since the last applied position (the press, the first time).
void GestureRecognizer::move(Contact& c, double x, double y, double h, std::vector<GestureAction>& out) {
    c.x = x;
    c.y = y;
    if (click_ && std::hypot(x - c.downX, y - c.downY) <= slop_) return;
    click_ = false;
    if (h <= 0) return;
    const double dx = (x - c.fromX) / h, dy = (y - c.fromY) / h;
    c.fromX = x;
    c.fromY = y;
    switch (mode_) {
        case Orbit: out.push_back({GestureAction::Orbit, dx, dy}); break;
        case Pan: out.push_back({GestureAction::Pan, dx, dy}); break;
        case Dolly: out.push_back({GestureAction::Dolly, 0, 0, -dy * kDollyStepsPerHeight}); break;
        default: break;
    }
}

// Two contacts (the first two pressed): the change of their spread dollies, their midpoint's
// motion pans. Each contact's move is applied on its own; the steps of a pair of moves add up
// to the spread's whole change.
void GestureRecognizer::pinch(Contact& c, double x, double y, double h, std::vector<GestureAction>& out) {
    const size_t k = size_t(&c - contacts_.data());
    if (k > 1) {  // a third finger
        c.x = x;
        c.y = y;
        return;
    }
    Contact& other = contacts_[1 - k];
    const double before = std::hypot(c.x - other.x, c.y - other.y), after = std::hypot(x - other.x, y - other.y);
    const double dx = (x - c.x) / 2, dy = (y - c.y) / 2;  // the midpoint's motion
    c.x = x;
    c.y = y;
    if (h <= 0) return;
    if (before > 0 && after > 0 && before != after)
        out.push_back({GestureAction::Dolly, 0, 0, std::log(after / before) / std::log(1 / kDollyStepFactor)});
    if (dx != 0 || dy != 0) out.push_back({GestureAction::Pan, dx / h, dy / h});
}

void GestureRecognizer::release(int id, bool cancelled, std::vector<GestureAction>& out) {
    Contact* c = find(id);
    if (!c) return;
    if (!cancelled && click_ && contacts_.size() == 1) {
        GestureAction pick{GestureAction::Pick};
        pick.x = c->downX;
        pick.y = c->downY;
        pick.add = add_;
        out.push_back(pick);
    }
    const bool wasPinch = mode_ == Pinch;
    contacts_.erase(contacts_.begin() + (c - contacts_.data()));
    click_ = false;
    if (contacts_.empty()) mode_ = None;
    else if (contacts_.size() == 1 && wasPinch) {  // the finger left goes on orbiting from where it is
        mode_ = Orbit;
        contacts_[0].fromX = contacts_[0].x;
        contacts_[0].fromY = contacts_[0].y;
    }
}

void clickSelection(std::vector<int>& selection, int plate, bool add) {
    if (!add) {
        selection.clear();
        if (plate >= 0) selection.push_back(plate);
        return;
    }
    if (plate < 0) return;
    const auto at = std::find(selection.begin(), selection.end(), plate);
    if (at != selection.end()) selection.erase(at);
    else selection.push_back(plate);
}

void followPick(std::vector<int>& selection, int picked) {
    if (selectionPick(selection) == picked) return;
    selection.clear();
    if (picked >= 0) selection.push_back(picked);
}

int selectionPick(const std::vector<int>& selection) { return selection.empty() ? -1 : selection.back(); }

}  // namespace stripview
