#pragma once
// The view events of a playing scene (the host's view draws them: host/app/scene_animation.h).
// Built here, one function each, so that they can move to the SDK's typed view events.
#include "planner/json.h"
#include "scene_player.h"

namespace planner::scenarios {

// {"type": "view.scene", "scene", "frame", "step", "time_s", "topology",
//  "meshes": [{"vertices": [[x, y, z], ...] (dm), "triangles": [[a, b, c], ...] (with topology)}],
//  "particles": {"positions": [[x, y, z], ...] (dm), "radius_dm"}}
// Positions are rounded to 1e-4 dm (0.01 mm): shorter to write and read, far below a pixel.
Json sceneFrameEvent(const SceneFrame& frame);
// {"type": "view.scene", "clear": true}: the view drops the scene.
Json sceneClearEvent();

}  // namespace planner::scenarios
