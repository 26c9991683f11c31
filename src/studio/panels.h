// The studio's panels, each with the widget state it owns; each draws itself once a frame over a StudioApp (its
// session for what it shows and changes, its viewport and other panels for what a click there opens).
#pragma once
#include <string>

namespace pinch::studio {

class StudioApp;

/// The main menu bar: File with its path fields (the commands that load and save read them), Edit and View.
struct MenuBar {
  char part_path[512] = "";
  char skeleton_path[512] = "skeleton.json";
  char session_path[512] = "session.pinch.json";
  void draw(StudioApp& app);
};

/// The file browser: parts, or Pinch gripper files (.json).
struct FileBrowser {
  bool open = false;
  bool grippers = false;
  std::string dir = ".";
  void show(bool gripper_files) { open = true, grippers = gripper_files; }
  void draw(StudioApp& app);
};

/// Parameters: the part line, Generate and its progress, the parameter table, the gripper, the view options.
struct ParametersPanel {
  void draw(StudioApp& app);

 private:
  void part_line(StudioApp& app);
  void generate_row(StudioApp& app);
  void parameter_widgets(StudioApp& app);
  void gripper_widgets(StudioApp& app);
  void view_options(StudioApp& app);
  void grasp_set_table(StudioApp& app);
};

/// The skeleton: its nodes and segments, the suggestion, the active node's position.
struct SkeletonPanel {
  void draw(StudioApp& app);
};

/// Inspect and piles: the click mode, the pile and its pick and depth camera, the inspected grasp, {N}.
struct InspectorPanel {
  char nominal_path[512] = "nominal.json";
  char camera_path[512] = "assets/cameras/d435_overhead.json";
  int noise = 0;        ///< index into sensing::NoiseModel
  int sensed_part = -1;  ///< the true part whose pose error is shown, -1: none
  void draw(StudioApp& app);

 private:
  void pile_controls(StudioApp& app);
  void pick_controls(StudioApp& app);
  void sensed_controls(StudioApp& app);
  void inspected_grasp(StudioApp& app);
  void nominal_list(StudioApp& app);
};

/// The status line, and the words shown over a view whose filter shows nothing.
struct StatusLine {
  void draw(StudioApp& app);
};

}  // namespace pinch::studio
