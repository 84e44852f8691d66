# libFuzzer targets, one per parser or loader (docs/robustness.md). Built by
# `make fuzz` (scripts/fuzz.sh) with clang-14 in build-asan, never by the
# release build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VALGUS_FUZZ needs clang (libFuzzer): configure with CXX=clang++-14")
endif()
function(valgus_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(fuzz_${name} PRIVATE valgus)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()
foreach(name scene_json ply spectrum_csv color_convert texture)
  valgus_fuzz_target(${name} ${name}_fuzz.cpp)
endforeach()
# The mesh loaders that go through a file: one source, one target per extension.
foreach(ext obj stl gltf)
  valgus_fuzz_target(${ext} mesh_file_fuzz.cpp)
  target_compile_definitions(fuzz_${ext} PRIVATE FUZZ_EXTENSION=".${ext}")
endforeach()
