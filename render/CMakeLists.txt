# OpenGL, the slab algorithm and the GL contexts. Takes a scene in memory.
set(shader_sources polygon.vert polygon.frag slice.vert slice.frag fragment_resolve.vert fragment_resolve.frag
  saturation_mask.vert saturation_mask.frag background.frag)
set(shader_headers)
foreach(shader ${shader_sources})
  set(output ${CMAKE_CURRENT_BINARY_DIR}/shaders/${shader}.h)
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader} -DOUTPUT=${output}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shader.cmake
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/${shader} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shader.cmake)
  list(APPEND shader_headers ${output})
endforeach()

add_library(dovetail_render
  ${shader_headers}
  gl_functions.cpp
  context/context_factory.cpp
  context/osmesa_context.cpp
  context/egl_context.cpp
  context/glfw_context.cpp
  frame_stats.cpp
  frame_view.cpp
  mesh_origin.cpp
  order_bound.cpp
  slab_layout.cpp
  slab_buckets.cpp
  bsp_tree.cpp
  bsp_forest.cpp
  brick_occupancy.cpp
  brick_boxes.cpp
  proxy_coverage.cpp
  slice_polygons.cpp
  slice_shader.cpp
  volume_shading.cpp
  gradient_textures.cpp
  image_texture.cpp
  shader_program.cpp
  render_target.cpp
  saturation_mask.cpp
  background_pass.cpp
  fragment_counts.cpp
  sample_positions.cpp
  volume_textures.cpp
  mesh_buffers.cpp
  frame_slices.cpp
  triangle_bucketing.cpp
  intra_slab_order.cpp
  storage_order.cpp
  bsp_order.cpp
  adaptive_order.cpp
  fragment_lists.cpp
  volume_sampling.cpp
  preintegration_table.cpp
  preintegration_textures.cpp
  preintegration_shader.cpp
  transfer_capacity.cpp
  medium_programs.cpp
  slab_renderer.cpp
  renderer_update.cpp
  window_present.cpp
  context_limits.cpp
  error_metrics.cpp
  reference/reference_renderer.cpp)
target_include_directories(dovetail_render PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(dovetail_render PUBLIC dovetail_scene dovetail_geometry dovetail_exact_integration
  PRIVATE PkgConfig::OSMESA PkgConfig::EGL PkgConfig::GLFW Threads::Threads)

# The exact reference's volume integration without OpenGL: the reference
# renderer and picking (planning/) composite volumes with the same code.
add_library(dovetail_exact_integration reference/exact_volume_integration.cpp)
target_link_libraries(dovetail_exact_integration PUBLIC dovetail_scene)

# The quality models (GL-free): render --max-error / --target-ms fit them, and
# the viewer's interactive quality (ui/interactive_quality.h) fits the time model too.
add_library(dovetail_quality_model quality_model.cpp)
target_include_directories(dovetail_quality_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dovetail_render PUBLIC dovetail_quality_model)
