# The benchmark harness (issue 4): the llvmpipe reference renderer, the image
# comparison tool and the mesh generator. Built only with -DVALGUS_BENCH=ON.
set(OpenGL_GL_PREFERENCE GLVND)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)

add_executable(make_meshes make_meshes.cpp)
target_link_libraries(make_meshes PRIVATE glm::glm)

# The machine speed probe the benchmark runs before each round.
add_executable(speed_probe speed_probe.cpp)

add_executable(compare_png compare_png.cpp)
target_link_libraries(compare_png PRIVATE PNG::PNG)

add_executable(gl_reference gl_reference.cpp gl_context.cpp gl_glsl.cpp gl_program.cpp gl_scene.cpp gl_shadow_maps.cpp
                            gl_target.cpp gl_textures.cpp)
# src/ for raster/light_projection.h: the shadow maps' projections are valgus's own.
target_include_directories(gl_reference PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(gl_reference PRIVATE valgus OpenGL::OpenGL OpenGL::EGL CLI11::CLI11)

foreach(tool make_meshes compare_png gl_reference speed_probe)
  target_compile_options(${tool} PRIVATE -Wall -Wextra)
endforeach()

# The ray-tracing benchmark's converter to POV-Ray 3.7 (bench/ray_run.sh).
add_executable(pov_scene pov_scene.cpp)
target_link_libraries(pov_scene PRIVATE valgus)
target_compile_options(pov_scene PRIVATE -Wall -Wextra)

# Embree's own ray throughput on the benchmark scenes, without shading.
add_executable(embree_rays embree_rays.cpp)
target_include_directories(embree_rays PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(embree_rays PRIVATE valgus embree TBB::tbb)
target_compile_options(embree_rays PRIVATE -Wall -Wextra)
