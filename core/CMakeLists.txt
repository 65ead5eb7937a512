# The core library: meshes, fields, covers. Pure C++ (Eigen, GLM, tinygltf); never GL,
# Emscripten or ImGui. Each module is a folder; every .cpp in it is part of the library.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(bcs_core STATIC ${core_sources})
target_include_directories(bcs_core PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(bcs_core PUBLIC bcs_thirdparty)
if(NOT EMSCRIPTEN)
  target_compile_options(bcs_core PRIVATE -Wall -Wextra -Wno-unused-parameter)
endif()
