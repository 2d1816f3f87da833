# The edit model: the Document, its commands and undo history. No GL, no
# ImGui, no files; io/ only for the scene file's JSON value forms.
add_library(dovetail_edit
  change_report.cpp
  command_registry.cpp
  scene_commands.cpp
  plan_commands.cpp
  undo_history.cpp
  document.cpp
  session_recorder.cpp
  session_player.cpp
  scalpel_depth_command.cpp
  scalpel_path_command.cpp
  clearance_setups_command.cpp
  plan_list_commands.cpp
  scalpel_blade_command.cpp)
target_link_libraries(dovetail_edit PUBLIC dovetail_scene dovetail_io nlohmann_json::nlohmann_json
  PRIVATE dovetail_planning)  # the scalpel's pose on its path
