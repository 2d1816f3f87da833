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

dovetail_test(scene_tests scene/transfer_function_test.cpp scene/volume_test.cpp)

dovetail_test(io_tests io/scene_file_test.cpp io/image_file_test.cpp)
target_link_libraries(io_tests PRIVATE dovetail_io)

dovetail_test(slab_tests render/slab_layout_test.cpp render/slab_buckets_test.cpp)
target_link_libraries(slab_tests PRIVATE dovetail_render)

# Image tests: rendered through OSMesa (no display, no GPU).
dovetail_test(gl_tests render/gl_test_support.cpp render/compositing_test.cpp
  render/slab_rule_test.cpp render/volume_test.cpp)
target_link_libraries(gl_tests PRIVATE dovetail_render)

dovetail_test(cli_tests app/cli_test.cpp)
add_dependencies(cli_tests dovetail)
