#include "renderer/preview/preview_subject.h"

#include "renderer/render/deformed_mesh.h"
#include "renderer/render/frame_renderer.h"
#include "renderer/render/shot_frame.h"
#include "scene/layers.h"

namespace morphox {

PreviewSubject preview_subject(const PreparedScene& prepared) {
  PreviewSubject subject;
  subject.width = prepared.settings.canvas_width;
  subject.height = prepared.settings.canvas_height;
  subject.fps = prepared.settings.fps;
  subject.render = [&prepared](int frame) { return render_frame(prepared, frame); };
  subject.cages = [&prepared](int frame) {
    return std::vector<PreviewOutline>{
        {prepared.timeline.pose_at(frame), prepared.settings.canvas_offset}};
  };
  subject.meshes = [&prepared](int frame) {
    std::vector<PreviewMesh> meshes;
    if (prepared.settings.mapping == Mapping::forward && !prepared.mesh.triangles.empty()) {
      meshes.push_back({deformed_canvas_vertices(prepared, prepared.timeline.pose_at(frame)),
                        prepared.mesh.triangles});
    }
    return meshes;
  };
  return subject;
}

PreviewSubject preview_subject(const PreparedShot& shot) {
  PreviewSubject subject;
  subject.width = shot.window.width;
  subject.height = shot.window.height;
  subject.fps = shot.scene.timeline.fps;
  subject.render = [&shot](int frame) { return render_shot_frame(shot, frame); };
  auto visible = [&shot](std::size_t i, int frame) {
    return value_at(shot.scene.layers[i].visible, frame);
  };
  subject.cages = [&shot, visible](int frame) {
    std::vector<PreviewOutline> cages;
    const std::vector<LayerPlacement> placed = place_layers(shot, frame);
    for (std::size_t i = 0; i < placed.size(); ++i) {
      if (!shot.scene.layers[i].has_cage() || !visible(i, frame)) continue;
      cages.push_back({placed[i].cage, Vec2{0.0, 0.0} - shot.window.origin});
    }
    return cages;
  };
  subject.meshes = [&shot, visible](int frame) {
    std::vector<PreviewMesh> meshes;
    const std::vector<LayerPlacement> placed = place_layers(shot, frame);
    for (std::size_t i = 0; i < placed.size(); ++i) {
      const PreparedScene& prepared = shot.layers[i].prepared;
      if (prepared.settings.mapping != Mapping::forward || !visible(i, frame)) continue;
      meshes.push_back({deformed_canvas_vertices(prepared, placed[i].pose, placed[i].shift),
                        prepared.mesh.triangles});
    }
    return meshes;
  };
  return subject;
}

}  // namespace morphox
