# Google Benchmark targets: CPU parts of a frame, apart from the GL work.
find_package(benchmark REQUIRED)

# The paper's alternatives to bucketing: benchmark code, which the dovetail
# program and the GL tests provide to the renderer (paper_assignments.h).
add_library(dovetail_paper_assignments paper_assignments.cpp)
target_link_libraries(dovetail_paper_assignments PUBLIC dovetail_render)
target_include_directories(dovetail_paper_assignments PUBLIC ${PROJECT_SOURCE_DIR})

add_executable(bucketing_benchmark bucketing_benchmark.cpp)
target_link_libraries(bucketing_benchmark PRIVATE dovetail_render benchmark::benchmark)
target_include_directories(bucketing_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(volume_load_benchmark volume_load_benchmark.cpp)
target_link_libraries(volume_load_benchmark PRIVATE dovetail_io gdcmMSFF gdcmDSED gdcmCommon)
target_include_directories(volume_load_benchmark PRIVATE ${PROJECT_SOURCE_DIR} ${GDCM_INCLUDE_DIRS})

add_executable(order_benchmark order_benchmark.cpp)
target_link_libraries(order_benchmark PRIVATE dovetail_render benchmark::benchmark)
target_include_directories(order_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(session_recording_benchmark session_recording_benchmark.cpp)
target_link_libraries(session_recording_benchmark PRIVATE dovetail_edit benchmark::benchmark)
target_include_directories(session_recording_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

add_executable(clearance_benchmark clearance_benchmark.cpp)
target_link_libraries(clearance_benchmark PRIVATE dovetail_planning benchmark::benchmark)
target_include_directories(clearance_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

# A transfer-function edit against a frame (issue 10): OpenGL through OSMesa.
add_executable(transfer_edit_benchmark transfer_edit_benchmark.cpp)
target_link_libraries(transfer_edit_benchmark PRIVATE dovetail_render dovetail_io dovetail_edit benchmark::benchmark)
target_include_directories(transfer_edit_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
# The sample scenes are found in the source tree it was built from (or $DOVETAIL_SOURCE).
target_compile_definitions(transfer_edit_benchmark PRIVATE DOVETAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Replay's cost per frame against render's on the same states (bench/replay_overhead.sh).
if(TARGET dovetail_ui_support)
  add_executable(replay_overhead_benchmark replay_overhead_benchmark.cpp)
  target_link_libraries(replay_overhead_benchmark PRIVATE dovetail_ui_support dovetail_render dovetail_edit dovetail_io)
  target_include_directories(replay_overhead_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
endif()

# One click of the viewer's pick mode on the head CT and the plate (issue 13, item 1).
add_executable(pick_click_benchmark pick_click_benchmark.cpp)
target_link_libraries(pick_click_benchmark PRIVATE dovetail_planning dovetail_io benchmark::benchmark)
target_include_directories(pick_click_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(pick_click_benchmark PRIVATE DOVETAIL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Issue 13's leftover: the bsp pieces' band values re-sent whole when the pieces change.
add_executable(piece_values_benchmark piece_values_benchmark.cpp)
target_link_libraries(piece_values_benchmark PRIVATE dovetail_render benchmark::benchmark)
target_include_directories(piece_values_benchmark PRIVATE ${PROJECT_SOURCE_DIR})

# A drag's frames against the viewer's target: the learned time model against
# the proportional estimate it replaced (issue 12, item 2).
if(TARGET dovetail_ui_math)
  add_executable(drag_quality_benchmark drag_quality_benchmark.cpp)
  target_link_libraries(drag_quality_benchmark PRIVATE dovetail_ui_math dovetail_render dovetail_io)
  target_include_directories(drag_quality_benchmark PRIVATE ${PROJECT_SOURCE_DIR})
endif()
