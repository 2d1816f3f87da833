# The interactive front end: GLFW window and Dear ImGui panels. It edits the
# scene and asks render/ for frames; it holds no rendering algorithm.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
add_library(dovetail_ui viewer.cpp camera_orbit.cpp scene_panel.cpp)
target_link_libraries(dovetail_ui PUBLIC dovetail_scene
  PRIVATE dovetail_io dovetail_render PkgConfig::IMGUI PkgConfig::GLFW ${CMAKE_DL_LIBS})
