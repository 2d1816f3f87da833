# The planning tools' logic with no OpenGL, no ImGui and no files: slices
# through volumes and what they show.
add_library(dovetail_planning slice_image.cpp)
target_include_directories(dovetail_planning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dovetail_planning PUBLIC dovetail_scene dovetail_geometry)
