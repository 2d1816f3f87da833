# Plain scene data shared by io/, render/ and ui/: no files, no OpenGL.
add_library(dovetail_scene
  transfer_function.cpp
  volume.cpp
  procedural_volume.cpp
  procedural_mesh.cpp
  mesh.cpp
  sample_meshes.cpp
  transform.cpp
  camera.cpp
  view_ray.cpp
  voxel_data.cpp
  render_settings.cpp
  scene_objects.cpp
  transfer_presets.cpp
  volume_shading.cpp
  shading_normals.cpp)
target_include_directories(dovetail_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dovetail_scene PUBLIC glm::glm)
