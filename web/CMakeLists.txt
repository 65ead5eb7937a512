# The web app: core + WebGL2 renderer + Dear ImGui panels + the JS bridge, linked into
# public/app.js + public/app.wasm (an ES module factory, see web/README.md).
set(imgui_dir "${PROJECT_SOURCE_DIR}/build/_deps/imgui/src")
if(NOT EXISTS "${imgui_dir}/imgui.cpp")
  message(FATAL_ERROR "Dear ImGui sources are missing in ${imgui_dir}: run scripts/fetch_imgui.sh")
endif()

# Dear ImGui 1.86 from Debian's source package: the library and its OpenGL ES 3 renderer.
# The platform side (input, display size, time) is ours: web/platform/imgui_layer.cpp.
add_library(bcs_imgui STATIC
  "${imgui_dir}/imgui.cpp" "${imgui_dir}/imgui_draw.cpp" "${imgui_dir}/imgui_tables.cpp"
  "${imgui_dir}/imgui_widgets.cpp" "${imgui_dir}/backends/imgui_impl_opengl3.cpp")
target_include_directories(bcs_imgui SYSTEM PUBLIC "${imgui_dir}" "${imgui_dir}/backends")
target_compile_definitions(bcs_imgui PUBLIC IMGUI_IMPL_OPENGL_ES3 IMGUI_DISABLE_DEMO_WINDOWS
                                            IMGUI_DISABLE_DEBUG_TOOLS)
# The item hooks (defined in web/platform/ui_items.cpp) report every widget's label.
target_compile_definitions(bcs_imgui PRIVATE IMGUI_ENABLE_TEST_ENGINE)
target_link_libraries(bcs_imgui PUBLIC bcs_thirdparty)  # same -fexceptions as everything

# Shaders: every shaders/*.glsl becomes a string in a generated .cpp (no runtime fetch).
file(GLOB shader_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/shaders/*.glsl")
set(shader_cpp "${CMAKE_CURRENT_BINARY_DIR}/shader_sources_embedded.cpp")
add_custom_command(
  OUTPUT "${shader_cpp}"
  COMMAND "${CMAKE_COMMAND}" -DOUT=${shader_cpp} -DSHADER_DIR=${PROJECT_SOURCE_DIR}/shaders
          -P "${CMAKE_CURRENT_SOURCE_DIR}/render/embed_shaders.cmake"
  DEPENDS ${shader_files} "${CMAKE_CURRENT_SOURCE_DIR}/render/embed_shaders.cmake"
  COMMENT "Embedding shaders/*.glsl" VERBATIM)

file(GLOB_RECURSE web_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(bcs_app ${web_sources} "${shader_cpp}")
target_include_directories(bcs_app PRIVATE "${PROJECT_SOURCE_DIR}")
set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/platform/ui_items.cpp" PROPERTIES
                            COMPILE_DEFINITIONS IMGUI_ENABLE_TEST_ENGINE)
target_link_libraries(bcs_app PRIVATE bcs_core bcs_imgui)
target_compile_options(bcs_app PRIVATE -Wall -Wextra -Wno-unused-parameter)
# Only the `wasm` preset's build folder writes into public/ (what serve.sh and the browser
# tests serve); any other wasm build folder keeps its app in <build>/public, so parallel
# builds never leave public/ with an app.js and an app.wasm from two different links.
if(CMAKE_BINARY_DIR STREQUAL "${PROJECT_SOURCE_DIR}/build/wasm")
  set(app_out "${PROJECT_SOURCE_DIR}/public")
else()
  set(app_out "${CMAKE_BINARY_DIR}/public")
endif()
set(BCS_APP_OUTPUT_DIR "${app_out}" CACHE PATH "Folder for app.js + app.wasm")
# The sample meshes the page offers (public/js/scene_page.js) are test meshes: their one copy
# is in tests/data, and the build puts them unchanged beside the app (credits:
# public/samples/CREDITS.md), so the site ships exactly the files the tests check.
foreach(sample genus1_bob_small.ply genus0_box_khronos.gltf genus2_eight.off genus1_torus.obj)
  configure_file("${PROJECT_SOURCE_DIR}/tests/data/${sample}" "${BCS_APP_OUTPUT_DIR}/samples/${sample}" COPYONLY)
endforeach()
set_target_properties(bcs_app PROPERTIES
  OUTPUT_NAME app SUFFIX ".js"
  RUNTIME_OUTPUT_DIRECTORY "${BCS_APP_OUTPUT_DIR}")
# The shared flags (cmake/wasm_flags.cmake) and the app's own; why each: web/README.md
# ("Build flags").
target_link_options(bcs_app PRIVATE
  ${BCS_WASM_LINK_OPTIONS}
  -lembind
  -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2
  -sINITIAL_MEMORY=33554432
  -sMODULARIZE=1 -sEXPORT_ES6=1 -sEXPORT_NAME=createBcsApp
  -sENVIRONMENT=web
  -sFILESYSTEM=0
  -sDYNAMIC_EXECUTION=0
  -sEXPORTED_RUNTIME_METHODS=[])
