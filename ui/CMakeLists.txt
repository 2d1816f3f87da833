# The interactive front end: GLFW window and Dear ImGui panels. It edits the
# scene through the document (edit/) and asks render/ for frames; it holds no
# rendering algorithm and makes no GL call (render/window_present.h presents).
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The viewer's maths with no window, GL or ImGui, so tests link it alone:
# pixel rays, frames and poses, handles and their drags, camera moves,
# transfer-function point edits, histograms and the interactive quality.
add_library(dovetail_ui_math camera_orbit.cpp standard_views.cpp axis_frames.cpp handle_geometry.cpp
  handle_drag.cpp handle_settings.cpp transfer_editing.cpp volume_histogram.cpp interactive_quality.cpp
  frame_time_model.cpp)
target_link_libraries(dovetail_ui_math PUBLIC dovetail_scene dovetail_quality_model)

# What the window needs beside ImGui: loading off the UI thread, saving, the title,
# the replay timeline and recording from it.
add_library(dovetail_ui_support scene_loading.cpp plan_saving.cpp replay_timeline.cpp session_recording.cpp
  scalpel_path_editing.cpp)
target_link_libraries(dovetail_ui_support PUBLIC dovetail_edit dovetail_io dovetail_planning Threads::Threads)

# Placing plan points by picking, the landmark registration's figures and
# Register, and their part of the viewer's state (no window, GL or ImGui).
add_library(dovetail_ui_planning pick_mode.cpp landmark_registration.cpp planning_state.cpp)
target_link_libraries(dovetail_ui_planning PUBLIC dovetail_scene dovetail_planning dovetail_edit dovetail_io)

add_library(dovetail_ui viewer_window.cpp input_queue.cpp viewer_context.cpp file_actions.cpp scene_panel.cpp
  mesh_panel.cpp volume_panel.cpp transfer_function_editor.cpp handles_overlay.cpp camera_controls.cpp
  session_panel.cpp slice_views.cpp scalpel_path_panel.cpp clearance_panel.cpp)
target_sources(dovetail_ui PRIVATE planning_tools.cpp landmark_panel.cpp measurement_panel.cpp planning_overlay.cpp
  name_field.cpp)
target_link_libraries(dovetail_ui PUBLIC dovetail_scene dovetail_ui_math dovetail_ui_support dovetail_ui_planning
  PRIVATE dovetail_io dovetail_edit dovetail_render dovetail_planning PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})
