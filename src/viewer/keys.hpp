// The viewer's keys, one table for every front end (`stripview view`, the web page): each key
// is a command or a settings change of the viewer core, never logic of its own.
//
//   if (std::optional<std::string> said = stripview::pressKey(viewer, "ArrowRight"))
//       log(*said);                               // "next frame"; nullopt: not a viewer key
//
// Keys are named as the DOM's KeyboardEvent.key does: one character (" ", "l", "+", "1") or
// "ArrowLeft", "ArrowRight", "Home", "End". The keys that belong to a front end (quit, save a
// screenshot, record a video, save a view) are not here.
//   space play/pause   ArrowLeft/ArrowRight previous/next stored frame   Home/End first/last
//   l loop   + (or =) / - zoom x2 / /2   e exact/simplified   r rigid ends   o overlay
//   n exact/rotated normals   c field colours   m colour map   d level of detail auto/off
//   a antialiasing (auto, on, off)   i pins   p pulleys (cut, off, translucent, opaque)   f fit
//   1-4 iso/top/front/side
//   t track the picked plate: its chord frame, then its midpoint only, then off
//   h the chain map overlay (the shown quantity by plate over time, viewer/map_overlay.hpp)
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace stripview {

class Viewer;

// Applies `key` to the viewer; returns what it did (the line `stripview view --verbose`
// prints), or nullopt when the key is none of the viewer's.
std::optional<std::string> pressKey(Viewer& v, std::string_view key);

}  // namespace stripview
