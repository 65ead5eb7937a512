# Header-only libraries from Debian's -dev packages, as one interface target `bcs_thirdparty`.
# The Emscripten sysroot must not see /usr/include (it would pull in glibc headers), so for
# the wasm build we expose each library through a folder of symlinks in the build tree.
add_library(bcs_thirdparty INTERFACE)
if(EMSCRIPTEN)
  set(sysinc "${CMAKE_BINARY_DIR}/sysinc")
  file(MAKE_DIRECTORY "${sysinc}")
  foreach(item glm nlohmann tiny_gltf.h)
    if(NOT EXISTS "${sysinc}/${item}")
      file(CREATE_LINK "/usr/include/${item}" "${sysinc}/${item}" SYMBOLIC)
    endif()
  endforeach()
  target_include_directories(bcs_thirdparty SYSTEM INTERFACE /usr/include/eigen3 "${sysinc}")
else()
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  target_link_libraries(bcs_thirdparty INTERFACE Eigen3::Eigen)
endif()
# tinygltf: geometry only (no image decoding, so stb is not needed at all).
target_compile_definitions(bcs_thirdparty INTERFACE
  TINYGLTF_NO_STB_IMAGE TINYGLTF_NO_STB_IMAGE_WRITE TINYGLTF_NO_EXTERNAL_IMAGE
  GLM_FORCE_CXX17 EIGEN_MPL2_ONLY)
if(EMSCRIPTEN)
  target_compile_options(bcs_thirdparty INTERFACE -fexceptions)
  target_link_options(bcs_thirdparty INTERFACE -fexceptions)
endif()
