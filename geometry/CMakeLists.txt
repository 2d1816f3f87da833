# Geometry with no scene semantics, no files and no OpenGL: ray queries over
# triangles (the reference renderer's and the planning tools' picking), nearest
# points, distance transforms; meshes as OpenMesh half-edge structures:
# closed-surface checks and cross-sections.
add_library(dovetail_geometry
  watertight_ray.cpp
  triangle_bvh.cpp
  closest_point.cpp
  distance_transform.cpp
  half_edge_mesh.cpp
  mesh_cross_section.cpp)
target_include_directories(dovetail_geometry PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dovetail_geometry PUBLIC glm::glm OpenMeshCore)
