cmake_minimum_required(VERSION 3.20)
project(Dovetail LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)
# GCC 12 warns falsely on "literal" + std::string at -O3 (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

option(DOVETAIL_BUILD_TESTS "Build the test suite" ON)
option(DOVETAIL_BUILD_UI "Build the GLFW + Dear ImGui viewer" ON)
# The corrupt-input tests under AddressSanitizer and UndefinedBehaviorSanitizer.
option(DOVETAIL_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(DOVETAIL_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs imgproc videoio)
find_package(TinyGLTF REQUIRED)
find_package(GDCM REQUIRED)
# Debian's NIFTIConfig.cmake points at /usr/lib/libznz.so, which it does not
# ship: find the libraries directly.
# The NIfTI-2 library reads NIfTI-1 files too.
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_package(ZLIB REQUIRED)
# Session files name their scene by its SHA-256.
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
# Planning tools: rigid and similarity fits by SVD (Eigen), half-edge meshes (OpenMesh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMesh REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)

add_subdirectory(geometry)
add_subdirectory(scene)
add_subdirectory(io)
add_subdirectory(edit)
add_subdirectory(planning)
add_subdirectory(render)
if(DOVETAIL_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
add_subdirectory(bench)

if(DOVETAIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
