# Planning tools on the scene, GL-free: picking, landmark registration,
# measurements, clearance, the scalpel path, slices
# through volumes. The scene model, geometry/ (ray
# and nearest-point queries, the distance transform) and Eigen (SVD fits).
add_library(dovetail_planning
  registration.cpp
  landmark_fit.cpp
  measurements.cpp
  picking.cpp
  clearance.cpp
  scalpel_path.cpp
  clearance_report.cpp
  slice_image.cpp
  path_view.cpp
  clearance_view.cpp)
target_include_directories(dovetail_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dovetail_planning PUBLIC dovetail_scene dovetail_geometry dovetail_exact_integration Eigen3::Eigen)
