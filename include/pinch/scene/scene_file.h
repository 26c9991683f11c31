// A scene's file (pinch-scene) and the files it names, loaded: what `pinch render`, the studio's sessions and the
// fuzzer read. Kept out of render, which draws what it is given and reads no file.
#pragma once
#include <string>

#include "pinch/render/draw_list.h"
#include "pinch/render/scene.h"

namespace pinch::io {
class JsonFields;
}

namespace pinch::scene {

using render::Scene;
using render::SceneData;

/// Reads the display fields a studio session keeps too (filter, colour_by, part_alpha, wireframe, top_percent) from
/// one JSON object into `scene`, each checked; absent ones keep the scene's values. Throws InputError naming the field.
void read_display_fields(io::JsonFields& fields, Scene& scene);

/// Strict reader and atomic writer of {"format": "pinch-scene", "version": 1, ...}; paths in the file are taken
/// relative to the file's folder. Throws InputError(path, field, why).
Scene read_scene(const std::string& path);
void write_scene(const std::string& path, const Scene& scene);

/// Loads every file the scene names. Throws InputError naming the file and field.
SceneData load_scene_data(const Scene& scene);

/// load_scene_data, then render::build_draw_list.
render::DrawList load_and_build(const Scene& scene);

}  // namespace pinch::scene
