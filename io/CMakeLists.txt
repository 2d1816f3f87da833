# Files to plain data and back: scene JSON, meshes, images. No OpenGL.
add_library(dovetail_io
  input_error.cpp
  json_fields.cpp
  scene_file.cpp
  scene_values.cpp
  plan_file.cpp
  planning_setups_file.cpp
  plan_objects_json.cpp
  session_file.cpp
  session_scene.cpp
  mesh_file.cpp
  text_mesh_files.cpp
  stl_file.cpp
  gltf_file.cpp
  image_file.cpp
  whole_file.cpp
  file_names.cpp
  volume_file.cpp
  rescale.cpp
  raw_volume.cpp
  nifti_volume.cpp
  nifti_header.cpp
  dicom_volume.cpp
  dicom_orientation.cpp
  slice_grid.cpp
  dicom_guard.cpp
  image_stack.cpp
  invesalius_project.cpp)
target_link_libraries(dovetail_io PUBLIC dovetail_scene nlohmann_json::nlohmann_json
  PRIVATE OpenSSL::Crypto TinyGLTF::TinyGLTF ${OpenCV_LIBS} ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY} ZLIB::ZLIB m
          gdcmMSFF gdcmDSED gdcmCommon)
target_include_directories(dovetail_io PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_include_directories(dovetail_io PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(dovetail_io PRIVATE _USE_MATH_DEFINES)
