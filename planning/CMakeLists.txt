# The planning tools' logic, GL-free: clearance, the scalpel path.
add_library(dovetail_planning
  clearance.cpp
  scalpel_path.cpp
  clearance_report.cpp)
target_include_directories(dovetail_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dovetail_planning PUBLIC dovetail_geometry dovetail_scene)
