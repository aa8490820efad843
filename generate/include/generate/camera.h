// The paper's view function: choosing a camera that shows the selected objects (LookAt) or, with
// nothing selected, the whole room.
//
// A candidate camera c is scored f(c) = vis_Sel(c) + b(scr_Sel(c)) + vis_all(c): vis_Sel the
// number of selected objects visible, vis_all the share of all objects visible, scr_Sel the
// share of the screen the selection covers and b a linear ramp from b(0.2) = 0 to b(0.4) = 1.
// LookAt samples 12 positions around the vertical axis through the selection, at a fixed height
// just above its boxes, aimed at its centroid. What "visible" means is a VisibilityFn, so tests
// and the editor can swap in their own; rayVisibility() is the Embree one.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "generate/model_mesh.h"
#include "generate/scene.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

/// What a camera sees of one scene object.
struct ObjectView {
  bool visible = false;      ///< At least one sample point seen unoccluded.
  double visible_share = 0;  ///< Share of the sample points seen. [0..1]
  /// Screen rectangle of the object's box: min u, min v, max u, max v, clipped to [0, 1]
  /// (u right, v down); empty (min > max) when the box is wholly behind the camera or off screen.
  std::array<double, 4> screen_rect{1, 1, 0, 0};
};

/// One ObjectView per scene object (Scene::objects order) for a camera.
using VisibilityFn = std::function<std::vector<ObjectView>(const Camera&)>;

/// The preview's aspect ratio (800 x 600), used for screen shares.
inline constexpr double kPreviewAspect = 4.0 / 3.0;

/// The terms of f(c).
struct CameraScore {
  double total = 0;
  double vis_sel = 0;  ///< Selected objects visible (a count).
  double scr_sel = 0;  ///< Screen share of the selection's rectangle. [0..1]
  double bonus = 0;    ///< b(scr_sel). [0..1]
  double vis_all = 0;  ///< Share of all objects visible. [0..1]
};

/// b: 0 at or below 0.2, 1 at or above 0.4, linear between.
double screenBonus(double screen_share);

/// f(c) for one camera. Unknown ids in selected_ids are ignored.
CameraScore cameraScore(const Scene& scene, const std::vector<std::string>& selected_ids,
                        const Camera& camera, const VisibilityFn& visibility);

/// The camera of the view function. With selected_ids naming objects: LookAt (12 positions
/// around the selection at height top + 0.3 m, at a distance that frames its bounding sphere,
/// moved inside the room and dropped when that brings them nearer than 60% of that distance,
/// e.g. behind a wall object; ordered from the first selected object's front so that ties
/// prefer a front view; the room's centre when every position is dropped). With none (or none
/// known): the overview, from each room corner raised above the walls and pulled back until the
/// whole floor and every object fit in a 4:3 frame, keeping the best f with every object selected.
/// fov_deg is 60.
Camera chooseCamera(const Scene& scene, const std::vector<std::string>& selected_ids,
                    const VisibilityFn& visibility);

/// Visibility by Embree rays: for each object, 9 points of its box (the centre and the corners
/// pulled 30% towards it) that lie in the 4:3, 60-degree frame are tested with one ray each; a
/// point is seen when the first hit is the object or lies beyond the point. Walls the camera is
/// outside of do not occlude (as in the preview). kb may be null (stand-in boxes); cache null
/// means the process-wide one. Errors: an Embree failure.
kb::Result<VisibilityFn> rayVisibility(const Scene& scene, const kb::KnowledgeBase* kb,
                                       ModelMeshCache* cache = nullptr);

}  // namespace generate
