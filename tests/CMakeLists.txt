find_package(GTest REQUIRED)
include(GoogleTest)

function(dovetail_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main dovetail_scene)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DOVETAIL_BINARY="$<TARGET_FILE:dovetail>"
    DOVETAIL_SOURCE="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

dovetail_test(scene_tests scene/transfer_function_test.cpp scene/volume_test.cpp scene/scene_objects_test.cpp
  scene/transfer_presets_test.cpp scene/volume_shading_test.cpp)

dovetail_test(io_tests io/scene_file_test.cpp io/image_file_test.cpp io/volume_file_test.cpp io/mesh_file_test.cpp
  io/plan_file_test.cpp io/dicom_geometry_test.cpp io/synthetic_dicom.cpp io/anatomy_test.cpp
  io/sample_sessions_test.cpp)
target_link_libraries(io_tests PRIVATE dovetail_io dovetail_edit ${OpenCV_LIBS} gdcmMSFF gdcmDSED gdcmCommon)
target_include_directories(io_tests PRIVATE ${GDCM_INCLUDE_DIRS})

dovetail_test(edit_tests edit/command_test.cpp edit/document_test.cpp edit/session_file_test.cpp
  edit/session_recording_test.cpp)
target_link_libraries(edit_tests PRIVATE dovetail_edit)
target_sources(edit_tests PRIVATE edit/scalpel_depth_test.cpp edit/scalpel_path_command_test.cpp)  # issue 13, item 5
target_sources(edit_tests PRIVATE edit/clearance_setups_command_test.cpp)  # issue 13, item 3
# Issue 13's leftovers: a path's blade changed; the planning lists set whole (the recorder's starting state).
target_sources(edit_tests PRIVATE edit/scalpel_blade_command_test.cpp edit/plan_list_commands_test.cpp)
target_link_libraries(edit_tests PRIVATE dovetail_planning)

dovetail_test(slab_tests render/slab_layout_test.cpp render/slab_buckets_test.cpp render/bsp_tree_test.cpp
  render/order_bound_test.cpp render/quality_model_test.cpp render/preintegration_table_test.cpp)
target_link_libraries(slab_tests PRIVATE dovetail_render)
target_sources(slab_tests PRIVATE render/brick_boxes_test.cpp)  # empty-space skipping (issue 12, item 4)

dovetail_test(geometry_tests geometry/triangle_bvh_test.cpp geometry/distance_transform_test.cpp
  geometry/closest_point_test.cpp geometry/half_edge_mesh_test.cpp geometry/mesh_cross_section_test.cpp)
target_link_libraries(geometry_tests PRIVATE dovetail_geometry)
target_sources(geometry_tests PRIVATE scene/sample_meshes_test.cpp)  # the sample meshes are closed solids

# Image tests: rendered through OSMesa (no display, no GPU).
dovetail_test(gl_tests render/gl_test_support.cpp render/compositing_test.cpp
  render/slab_rule_test.cpp render/volume_test.cpp render/reference_test.cpp render/hard_case_test.cpp
  io/plan_render_test.cpp render/sample_positions_test.cpp render/volume_limit_test.cpp
  render/exact_reference_test.cpp render/preintegration_test.cpp render/reference_comparison.cpp)
add_dependencies(gl_tests dovetail)
target_link_libraries(gl_tests PRIVATE dovetail_render dovetail_io dovetail_edit dovetail_paper_assignments)
# Precision and correctness of the GL path (issue 9).
target_sources(gl_tests PRIVATE render/depth_precision_test.cpp render/mesh_origin_test.cpp
  render/orthographic_lighting_test.cpp render/adaptive_bound_test.cpp
  render/eye_plane_test.cpp render/per_pixel_test.cpp)
# Visibility, opacity scale and incremental updates (issue 10, item 2).
target_sources(gl_tests PRIVATE render/visibility_test.cpp render/incremental_update_test.cpp)
target_sources(gl_tests PRIVATE render/renderer_update_test.cpp)
# Meshes coloured by clearance bands (issue 13, item 3).
target_sources(gl_tests PRIVATE render/vertex_bands_test.cpp)
# Early termination and the fragment counts (issue 12, item 4).
target_sources(gl_tests PRIVATE render/early_termination_test.cpp render/counted_frame.cpp
  render/early_termination_placement_test.cpp)
# The second hunt for hard cases: every order against both references.
target_sources(gl_tests PRIVATE render/hard_case_exact_test.cpp)
# Empty-space skipping: the same image, and what it spares against closed forms (issue 12, item 4).
dovetail_test(empty_space_tests render/gl_test_support.cpp render/counted_frame.cpp render/empty_space_test.cpp)
add_dependencies(empty_space_tests dovetail)
target_link_libraries(empty_space_tests PRIVATE dovetail_render dovetail_io)
target_sources(gl_tests PRIVATE render/transfer_capacity_test.cpp)
# Shaded volumes against closed forms and both references (issue 12, item 5).
dovetail_test(shading_tests render/gl_test_support.cpp render/volume_shading_test.cpp
  render/exact_shading_step_test.cpp)
target_link_libraries(shading_tests PRIVATE dovetail_render dovetail_edit)

# The viewer's GL-free maths: rays, frames and poses, handles, camera views.
# It links the renderer only to check against its projection and images.
if(TARGET dovetail_ui_math)
  dovetail_test(ui_math_tests ui/view_ray_test.cpp ui/axis_frames_test.cpp ui/handle_geometry_test.cpp
    ui/handle_drag_test.cpp ui/camera_views_test.cpp)
  target_link_libraries(ui_math_tests PRIVATE dovetail_ui_math dovetail_render)
endif()

dovetail_test(cli_tests app/cli_test.cpp app/context_limits_test.cpp)
target_link_libraries(cli_tests PRIVATE dovetail_render)
target_sources(cli_tests PRIVATE app/per_pixel_report_test.cpp)  # issue 9, item 11
target_sources(cli_tests PRIVATE app/clearance_command_test.cpp)  # issue 13, item 3
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(cli_tests dovetail)

dovetail_test(sweep_tests app/sweep_test.cpp)
target_link_libraries(sweep_tests PRIVATE nlohmann_json::nlohmann_json)
add_dependencies(sweep_tests dovetail)
# dovetail replay through the executable; OpenCV reads its video back.
dovetail_test(replay_tests app/replay_test.cpp)
add_dependencies(replay_tests dovetail)
target_link_libraries(replay_tests PRIVATE dovetail_io dovetail_edit opencv_videoio opencv_core)

# The window under a virtual X server, as a user would open it.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME Viewer.OpensUnderXvfbAndTakesAScreenshot
    COMMAND ${CMAKE_COMMAND} -DXVFB_RUN=${XVFB_RUN} -DDOVETAIL=$<TARGET_FILE:dovetail>
            -DSCENE=${PROJECT_SOURCE_DIR}/sample_data/scenes/quad_in_gel.json
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/viewer_screenshot.png
            -P ${CMAKE_CURRENT_SOURCE_DIR}/ui/viewer_screenshot_test.cmake)
  find_program(XDOTOOL xdotool)
  if(XDOTOOL)
    add_test(NAME Viewer.DrawsOnChangeOnly
      COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${CMAKE_CURRENT_SOURCE_DIR}/ui/viewer_idle_test.sh
              $<TARGET_FILE:dovetail> ${PROJECT_SOURCE_DIR}/sample_data/scenes/quad_in_gel.json)
  endif()
endif()

# The workstation's logic without a window: transfer-function edits, the
# histogram, the interactive quality, saving, the title, loading.
if(TARGET dovetail_ui_support)
  dovetail_test(ui_logic_tests ui/transfer_editing_test.cpp ui/interactive_quality_test.cpp ui/viewer_logic_test.cpp
    ui/replay_timeline_test.cpp)
  target_link_libraries(ui_logic_tests PRIVATE dovetail_ui_math dovetail_ui_support dovetail_edit dovetail_io)
  target_sources(ui_logic_tests PRIVATE ui/scalpel_path_editing_test.cpp)  # issue 13, item 5: the path panel
endif()
# Picking in the view and the landmark panel's logic (issue 13, items 1, 2, 6).
if(TARGET dovetail_ui_planning)
  dovetail_test(ui_planning_tests ui/pick_mode_test.cpp)
  target_link_libraries(ui_planning_tests PRIVATE dovetail_ui_planning)
endif()

# The workstation's window driven by real X input: Xvfb and xdotool (XTEST).
find_program(XVFB Xvfb)
find_program(XDOTOOL xdotool)
if(TARGET dovetail_ui AND XVFB AND XDOTOOL)
  dovetail_test(window_tests ui/window_test.cpp ui/window_driver.cpp)
  target_sources(window_tests PRIVATE ui/context_limits_window_test.cpp)  # issue 10: the context's limits
  target_sources(window_tests PRIVATE ui/acceptance_window_test.cpp)  # issue 10: done when
  target_sources(window_tests PRIVATE ui/interactive_quality_window_test.cpp)  # issue 12, item 2: the drag's quality
  target_sources(window_tests PRIVATE ui/load_error_window_test.cpp)  # a failed load's dialog, drawn without input
  target_sources(window_tests PRIVATE ui/save_as_window_test.cpp)  # Save as from the keyboard
  pkg_check_modules(X11 REQUIRED IMPORTED_TARGET x11)
  target_link_libraries(window_tests PRIVATE dovetail_io nlohmann_json::nlohmann_json PkgConfig::X11)
  add_dependencies(window_tests dovetail)
  # dovetail view --replay against dovetail replay of the same session.
  dovetail_test(replay_window_tests ui/replay_window_test.cpp ui/window_driver.cpp)
  target_link_libraries(replay_window_tests PRIVATE dovetail_io nlohmann_json::nlohmann_json PkgConfig::X11)
  add_dependencies(replay_window_tests dovetail)
  # The slice views and their linked cursor (issue 13, item 4).
  dovetail_test(slice_view_window_tests ui/slice_view_window_test.cpp ui/window_driver.cpp)
  target_link_libraries(slice_view_window_tests PRIVATE dovetail_io nlohmann_json::nlohmann_json PkgConfig::X11)
  add_dependencies(slice_view_window_tests dovetail)
  # Landmarks picked, registered, undone and saved; a measurement (issue 13, items 1, 2, 6).
  dovetail_test(landmark_window_tests ui/landmark_window_test.cpp ui/window_driver.cpp)
  target_link_libraries(landmark_window_tests PRIVATE dovetail_io nlohmann_json::nlohmann_json PkgConfig::X11)
  add_dependencies(landmark_window_tests dovetail)
  # The scalpel-path panel: the depth slider, the profile, the view along the path (issue 13, items 4-5).
  dovetail_test(scalpel_path_window_tests ui/scalpel_path_window_test.cpp ui/window_driver.cpp)
  target_link_libraries(scalpel_path_window_tests PRIVATE dovetail_io nlohmann_json::nlohmann_json PkgConfig::X11)
  add_dependencies(scalpel_path_window_tests dovetail)
  # Clearance bands live while a mesh is dragged (issue 13, item 3).
  dovetail_test(clearance_window_tests ui/clearance_window_test.cpp ui/window_driver.cpp)
  target_link_libraries(clearance_window_tests PRIVATE dovetail_io nlohmann_json::nlohmann_json PkgConfig::X11)
  add_dependencies(clearance_window_tests dovetail)
endif()

# Its own program: it replaces the global operator new to count allocations.
dovetail_test(allocation_tests render/allocation_test.cpp)
target_link_libraries(allocation_tests PRIVATE dovetail_render)

dovetail_test(corrupt_input_tests io/corrupt_input_test.cpp)
target_link_libraries(corrupt_input_tests PRIVATE dovetail_io ${OpenCV_LIBS})

# Planning tools (issue 13) against closed forms: registration, picking, measurements, clearance, the scalpel path.
dovetail_test(planning_tests planning/registration_test.cpp planning/picking_test.cpp planning/plan_objects_test.cpp
  planning/planning_cli_test.cpp planning/clearance_test.cpp planning/scalpel_path_test.cpp planning/slice_image_test.cpp
  planning/path_view_test.cpp planning/clearance_view_test.cpp planning/picking_anatomy_test.cpp)
target_link_libraries(planning_tests PRIVATE dovetail_planning dovetail_edit dovetail_io nlohmann_json::nlohmann_json)
add_dependencies(planning_tests dovetail)
target_sources(edit_tests PRIVATE edit/plan_commands_test.cpp)

# Quality by budget (issue 12, item 2): the choice against measured errors, and the options.
dovetail_test(quality_budget_tests app/quality_budget_test.cpp ${PROJECT_SOURCE_DIR}/app/quality_budget.cpp
  ${PROJECT_SOURCE_DIR}/app/command_line.cpp)
target_link_libraries(quality_budget_tests PRIVATE dovetail_render dovetail_io nlohmann_json::nlohmann_json)
add_dependencies(quality_budget_tests dovetail)

# bench/peer_ratios.py (the ratios bench/vtk_peer.py reports): plain python, no VTK.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME PeerRatios.Python COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench/peer_ratios_test.py)
endif()
