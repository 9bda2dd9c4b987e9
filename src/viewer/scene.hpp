// A scene file for `stripview render` and the gallery: one mesh, a list of strip states, and
// layers (how the strips are deformed and shaded), a camera, an image size.
//
//   {"mesh": {"kind": "box", "l": 1, "end": 0.25, "width": 0.3, "thickness": 0.04, "segments": 96},
//    "strips": [{"A": [...], "B": [...], "phi0": 0, "phi1": 0, "du0": 0, "du1": 0}, ...],
//    "zoom": 1, "mode": "exact", "rigid_ends": true, "normal": "exact",
//    "color": [0.72, 0.72, 0.74, 1],
//    "overlay": {"zoom": 0, "color": [0.2, 0.8, 0.3, 0.35]},
//    "field": {"colormap": "viridis", "range": [0, 1]},
//    "camera": {"direction": [0.3, -1, 0.8], "up": [0, 0, 1], "fov": 30},
//    "background": [1, 1, 1, 1], "width": 640, "height": 400}
//
// The top-level deformation and colour keys make the first layer; "overlay" (same keys,
// missing ones taken from the first layer) is drawn after it, translucent when its alpha < 1;
// "layers" (a list) replaces both for full control. "camera" with "eye"/"target" is used as
// given, with "direction" it is fitted to the deformed scene. Every key is documented in
// docs/cli.md ("Scene files"); every error names the file and the key path.
#pragma once

#include <string>
#include <vector>

#include "chain/chain.hpp"
#include "chain/mesh.hpp"
#include "chain/plate_mesh.hpp"
#include "core/prepared_strips.hpp"
#include "io/json_input.hpp"
#include "render/camera.hpp"
#include "render/render_types.hpp"  // StripDraw, LayerStyle, FieldStyle, BodyDraw, BodyStyle
#include "viewer/viewer_types.hpp"  // PulleyDisplay

namespace stripview {

struct ViewSettings;  // viewer/settings.hpp

struct SceneMesh {
    Mesh mesh;
    double l = 1;
    std::vector<PlateLevel> coarser;  // levels of detail after `mesh`, coarsest last (plateMeshes)
};

struct CameraSpec {
    bool fit = true;  // fit to the scene from `direction`
    glm::dvec3 direction{0.35, -1.0, 0.75}, up{0, 0, 1};
    Camera camera;    // when !fit
    // A close-up (ChainView focus): the fit frames plates focusFirst .. +focusCount alone.
    size_t focusFirst = 0, focusCount = 0;
};

// A layer draws every strip with its style; "shape": "rest" draws the undeformed mesh in
// place of the states (the paper's Fig. 9 green overlay).
struct SceneLayer {
    LayerStyle style;
    bool rest = false;
};


// The rigid bodies of a chain (pins, sheaves, meshes): one mesh per body type, the poses at
// this time, and how they are shown.
struct SceneBodies {
    SharedList<Mesh> meshes;       // per body type some body uses (chain/body_mesh.hpp); the run's
    BodyDraw draw;                 // meshOfBody indexes `meshes`; firstPickId = plate count
    std::vector<uint8_t> isPulley; // per body: a sheave (drawn per `pulleys`, the rest per `pins`)
    bool pins = true;
    PulleyDisplay pulleys = PulleyDisplay::Cut;
    // Coloured by BodyPose::field through `field` (settings `bodyfield`), else plain steel.
    bool fieldColors = false;
    FieldStyle field;
    // The chain's mid-plane (Cut keeps what lies beyond it from the camera).
    glm::dvec3 cutCentre{0.0}, cutNormal{0.0, 0.0, 1.0};
};

// Whether body i is shown (a picture draws it, an export writes it): a sheave unless
// pulleys=off, any other body unless pins=0, and only where its pose is valid.
bool bodyShown(const SceneBodies& b, size_t i);

struct Scene {
    SharedList<SceneMesh> meshes;  // a chain frame's are its run's (RunMeshes), not copies
    // meshExtent of each of `meshes` where the run measured them once (RunMeshes); empty (or
    // not one per mesh): sceneExtents measures them. Whoever gives the scene other meshes
    // gives it their extents or none.
    SharedList<MeshExtent> extents;
    StripDraw strips;
    SceneBodies bodies;
    std::vector<SceneLayer> layers;
    FieldStyle field;
    CameraSpec camera;
    glm::vec4 background{1, 1, 1, 1};
    int width = 640, height = 400;
    // Strips drawn once more over the layers, translucent orange: the selected plates (the
    // last one the picked). Past the strips' count or not visible: not drawn.
    std::vector<int> highlights;
    // Per layer, its strips prepared (prepareScene): the states of the layer (the rest shape
    // for a "rest" layer) at its zoom, read by the fit, the draws, picking and tracking.
    // Empty, or made before the states changed (a count or zoom that no longer matches):
    // each reader prepares its own.
    std::vector<PreparedStrips> prepared;
};

// Prepares every layer of the scene once (Scene::prepared), from its states as they are now:
// call it after the last change of the states, the visibility or the layers.
void prepareScene(Scene& scene);
// Whether scene.prepared is that of its layers (count, zoom and ends of each).
bool scenePrepared(const Scene& scene);
// The prepared strips of every layer: scene.prepared when scenePrepared, else made into
// `scratch` (prepareStrip once per strip and layer) and that returned.
const std::vector<PreparedStrips>& preparedLayers(const Scene& scene, std::vector<PreparedStrips>& scratch);
// The extent of each of the scene's meshes (render/culling.hpp meshExtent), for prepareStrips:
// scene.extents where it has one per mesh, else measured.
std::vector<MeshExtent> sceneExtents(const Scene& scene);
// Every strip's undeformed state (restState of its mesh's l): what a "rest" layer draws.
std::vector<StripState> restStates(const Scene& scene);

// The bodies of one group (pulleys, or the others) as the scene shows them (bodyShown): the
// scene's draw with visible set; what drawScene draws, and the fit and the vertex count read.
BodyDraw bodyGroup(const SceneBodies& b, bool pulleys);

// The vertices a draw of the scene sends: every shown strip's mesh per layer, and every shown
// body's (pins and pulleys as the scene shows them). What a picture costs grows with it.
size_t drawnVertices(const Scene& scene);

// The bounds of the deformed strips of every layer (vertices sampled from the mesh).
Bounds sceneBounds(const Scene& scene);

// What a fit frames: the points sceneBounds samples, or a close-up's plates alone (points
// and their bounds).
std::vector<glm::dvec3> sceneFitPoints(const Scene& scene);
Bounds sceneFitBounds(const Scene& scene);

// The camera the scene asks for at its image aspect (fitted, or as given).
Camera sceneCamera(const Scene& scene);

// `camera` with near and far planes around a scene of this radius, as cameraFrom(Orbit) sets
// them: what a camera given as eye/target/up (a view state) is drawn with.
Camera clippedCamera(Camera camera, double sceneRadius);

// A view state's camera (clipped to the scene) and picked plate applied to a chain frame's
// scene, as the viewer draws them: what `stripview render --state` renders.
void applyViewCamera(Scene& scene, const ViewSettings& s);

// The style of the pins or the pulleys of a scene (BodyStyle) for this camera.
BodyStyle bodyStyle(const Scene& scene, bool pulleys, const Camera& camera);

// The bounds of a scene (docs/limits.md): strips, segments of a box mesh, and the vertices of
// one mesh (the renderer draws a mesh with 16-bit indices). Unknown keys are refused.
constexpr size_t kMaxSceneStrips = 4096;
constexpr int kMaxSceneSegments = 2048;
constexpr size_t kMaxMeshVertices = 65535;
constexpr size_t kMaxSceneLayers = 16;
// strips x mesh vertices x layers: what the vertex stage processes per image. Memory and time
// grow with it (llvmpipe: about 100 bytes and 2 us a vertex, docs/limits.md).
constexpr size_t kMaxSceneVertices = 8000000;

// Throws InputError "<file>: <key path>: <problem>".
Scene parseScene(const Json& doc, const std::string& fileName);
Scene loadScene(const std::string& path);

}  // namespace stripview
