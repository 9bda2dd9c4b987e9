// The paper's comparison figures as scene files (scenes/gallery/*.json), embedded at build
// time by cmake/EmbedScenes.cmake.
#pragma once

#include <string>
#include <vector>

namespace stripview::gallery {

struct EmbeddedScene {
    std::string name;  // file name without .json, e.g. "fig9c-torsion"
    std::string json;
};

const std::vector<EmbeddedScene>& scenes();

}  // namespace stripview::gallery
