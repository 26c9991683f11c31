// The studio's viewport: fitting the camera, picking nodes, the session's draw list and the kept scene image.
#include "viewport.h"

#include <algorithm>
#include <cstdio>

#include "pinch/render/colour_map.h"
#include "pinch/sensing/sensed_figures.h"

namespace pinch::studio {

void Viewport::fit(const Document& doc, const FitRequest& request) {
  if (request.direction) camera.standard(*request.direction);  // a view direction turns the camera even with no part
  if (!doc.data.part) return;
  // at most about 4,000 points of the part's surface at each pose
  const auto& poses = request.poses;
  const auto& v = doc.data.part->mesh.vertices;
  const std::size_t stride = std::max<std::size_t>(1, v.size() * poses.size() / 4000);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < v.size() * poses.size(); i += stride) points.push_back(poses[i / v.size()] * v[i % v.size()]);
  camera.fit_into(points, width_, height_, free_viewport());
}

Eigen::AlignedBox2d Viewport::free_viewport() const {
  // the area the default panels leave: the parameter and skeleton panels on the left, the inspector on the right,
  // the menu bar and the status line; a window too narrow for that uses its whole width
  Eigen::AlignedBox2d free(Eigen::Vector2d(kLeftPanelsRight, kMenuHeight),
                           Eigen::Vector2d(width_ - kRightPanelWidth - 16, height_ - kStatusHeight));
  if (free.sizes().x() < 0.4 * width_) free = Eigen::AlignedBox2d(Eigen::Vector2d(0, kMenuHeight), Eigen::Vector2d(width_, height_ - kStatusHeight));
  return free;
}

Eigen::Vector2d Viewport::project(const Eigen::Vector3d& world) const {
  render::DrawList l;
  l.camera = camera.camera();
  return render::Renderer::project(l, world, width_, height_);
}

int Viewport::node_under(const std::vector<Eigen::Vector3d>& nodes, double x, double y) const {
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const Eigen::Vector2d p = render::Renderer::project(list_, nodes[i], width_, height_);
    if ((p - Eigen::Vector2d(x, y)).norm() < 8.0) return static_cast<int>(i);
  }
  return -1;
}

render::DrawList Viewport::pile_list(const Session& session) const {
  const Document& doc = session.doc;
  const PileResult& pile = *session.pile();
  const auto& pick = session.pick();
  const bool picking = pick && session.pick_frame() < pick->result.frames.size();
  const auto& sensed = session.sensed();
  if (!picking && sensed && session.sensed_show != SensedShow::kTruth)  // what the depth camera saw
    return session.sensed_show == SensedShow::kCloud
               ? sensing::cloud_draw_list(sensed->cloud, sensing::pile_view(doc.data.part->mesh, pile.pile), 4.0)
               : sensing::overlay_draw_list(doc.data.part->mesh, pile.pile, sensed->sensed);
  // the same scene layers `pinch render --pile --pile-grasps` draws
  render::SceneData pd;
  pd.part = doc.data.part;
  pd.pile = pile.pile;
  pd.pile_selection = pile.top;
  pd.pile_options = pile.shown;
  pd.gripper = doc.gripper;
  if (picking) {
    // a pick being played: the parts and the gripper's solids where the frame has them, the open gripper not
    const bin_picking::PickFrame& f = pick->result.frames[session.pick_frame()];
    pd.pile->poses = f.parts;
    pd.gripper_solids = f.gripper;
    pd.pile_options->first_gripper.reset();
  }
  render::Scene ps = session.scene;
  ps.inspect = -1;
  render::DrawList list = render::build_draw_list(ps, pd);
  if (picking) {
    const bin_picking::PickFrame& f = pick->result.frames[session.pick_frame()];
    char text[96];
    const bool last = session.pick_frame() + 1 == pick->result.frames.size();
    std::snprintf(text, sizeof text, "t = %.2f s%s%s", f.time, last ? "  " : "", last ? std::string(bin_picking::name(pick->result.outcome)).c_str() : "");
    const Eigen::AlignedBox2d free = free_viewport();
    list.overlay.text(float(free.min().x() + 16), float(free.min().y() + 16), text, render::colours::kInk, 2.0f);
  }
  return list;
}

void Viewport::rebuild(Session& session) {
  Document& doc = session.doc;
  doc.data.skeleton = doc.editor.skeleton();
  try {
    if (session.show_pile && session.pile()) {
      list_ = pile_list(session);
    } else {
      doc.data.gripper = doc.gripper;  // the inspected grasp's gripper: the panel's, box or described
      list_ = render::build_draw_list(session.scene, doc.data);
    }
  } catch (const std::exception& e) {
    session.status.error(e.what());
  }
  moving_list_.reset();
  built_view_revision_ = session.view_revision();
  built_editor_revision_ = doc.editor.revision();
}

void Viewport::draw(Session& session) {
  const bool rebuilt = built_view_revision_ != session.view_revision() || built_editor_revision_ != session.doc.editor.revision();
  if (rebuilt) rebuild(session);
  draw_list(rebuilt);
}

// the scene: thinned and fast while the view moves, the kept full-quality image at rest
void Viewport::draw_list(bool rebuilt) {
  const render::Camera view = camera.camera();
  const bool moving = last_camera_ && (view.eye != last_camera_->eye || view.target != last_camera_->target ||
                                       view.up != last_camera_->up || view.fov_deg != last_camera_->fov_deg);
  last_camera_ = view;
  list_.camera = view;  // node picking projects through it
  render::DrawList* shown = &list_;
  if (moving && list_.glyph_lines.points.size() / 4 > render::kGlyphsWhileMoving) {
    if (!moving_list_) moving_list_ = render::thin_glyphs(list_, render::kGlyphsWhileMoving);
    shown = &*moving_list_;
  }
  shown->camera = view;
  drawn_glyphs_ = shown->glyph_lines.points.size() / 4;
  if (moving) {
    // straight to the window, without multisampling and shadows: a moving view is drawn anew every frame, and the
    // kept image's extra pass and copy would only add to it; the first frame at rest draws the full image
    renderer_.draw(*shown, render::Renderer::Quality::kFast);
    kept_fresh_ = false;
  } else {
    // at rest the scene is drawn again only when it changed; otherwise its kept image is copied and only the UI
    // is drawn over it
    renderer_.draw_kept(*shown, rebuilt || !kept_fresh_ || shown != last_shown_);
    kept_fresh_ = true;
  }
  last_shown_ = shown;
}

}  // namespace pinch::studio
