# Planning tools on the scene: picking, landmark registration, measurements.
# No OpenGL: the scene model, geometry/ (ray queries) and Eigen (SVD fits).
add_library(dovetail_planning
  registration.cpp
  landmark_fit.cpp
  measurements.cpp
  picking.cpp)
target_include_directories(dovetail_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dovetail_planning PUBLIC dovetail_scene dovetail_geometry dovetail_exact_integration Eigen3::Eigen)
