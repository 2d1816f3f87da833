# The executables: thin wiring of io/, render/ and ui/.
add_executable(dovetail
  main.cpp
  command_line.cpp
  render_command.cpp
  compare_command.cpp
  info_command.cpp
  make_samples_command.cpp
  stats_output.cpp
  quality_budget.cpp
  sweep_command.cpp
  sweep_plan.cpp
  plot_script.cpp
  sweep_results.cpp
  replay_command.cpp
  session_video.cpp
  clearance_command.cpp
  plan_check_clearance.cpp
  register_command.cpp
  plan_check_command.cpp)
target_link_libraries(dovetail PRIVATE dovetail_io dovetail_edit dovetail_render dovetail_paper_assignments
  dovetail_planning nlohmann_json::nlohmann_json
  opencv_videoio)
# sweep --plot and replay --plot find their bench/ scripts in the source tree it was built from.
target_compile_definitions(dovetail PRIVATE DOVETAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(DOVETAIL_BUILD_UI)
  target_sources(dovetail PRIVATE view_command.cpp)
  target_link_libraries(dovetail PRIVATE dovetail_ui)
  target_compile_definitions(dovetail PRIVATE DOVETAIL_HAS_UI)
endif()
