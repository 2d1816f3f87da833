# The interactive front end: GLFW window and Dear ImGui panels. It edits the
# scene and asks render/ for frames; it holds no rendering algorithm.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The viewer's maths with no window, GL or ImGui, so tests link it alone:
# pixel rays, frames and poses, handles and their drags, camera moves.
add_library(dovetail_ui_math camera_orbit.cpp standard_views.cpp axis_frames.cpp handle_geometry.cpp
  handle_drag.cpp)
target_link_libraries(dovetail_ui_math PUBLIC dovetail_scene)

add_library(dovetail_ui viewer.cpp scene_panel.cpp)
target_link_libraries(dovetail_ui PUBLIC dovetail_scene dovetail_ui_math
  PRIVATE dovetail_io dovetail_render PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})
