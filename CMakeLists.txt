cmake_minimum_required(VERSION 3.20)
project(valgus VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# A compiler cache, when the machine has one, makes rebuilds in other
# checkouts cheap; the build does not need it.
find_program(VALGUS_CCACHE ccache)
if(VALGUS_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VALGUS_CCACHE})
endif()

# Sanitizer builds (docs/robustness.md): VALGUS_SANITIZE instruments
# everything with AddressSanitizer + UBSan (gcc or clang); VALGUS_FUZZ (clang
# only) also adds libFuzzer's coverage and builds the fuzz/ targets. Both live
# in their own build folder (build-asan), never in the release build.
option(VALGUS_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(VALGUS_FUZZ "Build the libFuzzer targets in fuzz/ (clang)" OFF)
# Which sanitizers: "address,undefined" always, except for one measured case
# (docs/robustness.md): fuzz_obj's long run under UBSan alone, because
# AddressSanitizer maps assimp's 16 MiB OBJ stream buffer afresh per input.
set(VALGUS_SANITIZER_LIST "address,undefined" CACHE STRING "-fsanitize= list of sanitizer builds")
if(VALGUS_SANITIZE OR VALGUS_FUZZ)
  set(VALGUS_SANITIZERS -fsanitize=${VALGUS_SANITIZER_LIST} -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  if(VALGUS_FUZZ)
    list(APPEND VALGUS_SANITIZERS -fsanitize=fuzzer-no-link)
  endif()
  add_compile_options(${VALGUS_SANITIZERS} -g)
  add_link_options(-fsanitize=${VALGUS_SANITIZER_LIST})
endif()

find_package(glm REQUIRED)
find_package(assimp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(TBB REQUIRED)
find_package(Freetype REQUIRED)
find_package(embree 3 REQUIRED)
find_package(SDL2 REQUIRED)
# Debian's python3 (with python3-numpy and python3-pytest), not whichever
# python3 comes first on PATH: the module and its tests need that one.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)

# The library: one folder per stage of the data flow (docs/design.md).
# Leaves (color, geometry, shading, image, texture, io, memory) never include raster, trace, scene or app;
# raster and trace never include each other.
file(GLOB VALGUS_SOURCES CONFIGURE_DEPENDS
  src/color/*.cpp
  src/geometry/*.cpp
  src/shading/*.cpp
  src/image/*.cpp
  src/texture/*.cpp
  src/memory/*.cpp
  src/io/*.cpp
  src/scene/*.cpp
  src/raster/*.cpp
  src/trace/*.cpp)
# The tables of data/ become one generated source (cmake/embed_data.cmake), so
# the library reads nothing from the source tree at run time.
file(GLOB_RECURSE VALGUS_DATA_FILES CONFIGURE_DEPENDS data/*.csv)
set(VALGUS_EMBEDDED_DATA ${CMAKE_CURRENT_BINARY_DIR}/generated/embedded_data.cpp)
add_custom_command(OUTPUT ${VALGUS_EMBEDDED_DATA}
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data -DOUT=${VALGUS_EMBEDDED_DATA}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_data.cmake
  DEPENDS ${VALGUS_DATA_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed_data.cmake
  COMMENT "Compiling data/ into the library")
# Compiled once into libvalgus.a and (VALGUS_SHARED, on by default) also
# libvalgus.so (docs/design.md, "Installing"). The objects are
# position-independent, as the Python module (a shared object that links
# them) needs, so the shared library costs one link, no second compile.
option(VALGUS_SHARED "Also build the shared libvalgus.so" ON)
add_library(valgus_objects OBJECT ${VALGUS_SOURCES} ${VALGUS_EMBEDDED_DATA})
set_target_properties(valgus_objects PROPERTIES POSITION_INDEPENDENT_CODE ON)
add_library(valgus STATIC $<TARGET_OBJECTS:valgus_objects>)
set_target_properties(valgus PROPERTIES EXPORT_NAME valgus_static)
set(VALGUS_LIBRARIES valgus)
if(VALGUS_SHARED)
  add_library(valgus_shared SHARED $<TARGET_OBJECTS:valgus_objects>)
  set_target_properties(valgus_shared PROPERTIES OUTPUT_NAME valgus EXPORT_NAME valgus
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  list(APPEND VALGUS_LIBRARIES valgus_shared)
endif()
# Highway (header-only use) compiles the SIMD kernels (lighting, vertex
# blocks, triangle setup, sRGB encoding) once per instruction set; shading/simd_level.cpp picks one at run time.
set(VALGUS_AVX2_FLAGS -mavx2 -mbmi2 -mfma -mf16c -mpclmul -maes)
set_source_files_properties(src/shading/batch_avx2.cpp src/raster/vertex_block_avx2.cpp src/raster/srgb_rows_avx2.cpp
  src/raster/setup_block_avx2.cpp PROPERTIES
  COMPILE_OPTIONS "${VALGUS_AVX2_FLAGS}")
# The rasterizer's copies also keep a * b + c unfused, so that all three
# compute the same depths as the baseline copy, bit for bit.
# The shadow-map lookup likewise, so that its light-space transforms round as
# the scalar glm arithmetic does.
# The Phong run kernel too: its positions and normals are the scalar
# barycentrics(), interpolate() and glm::normalize() bit for bit; the Gouraud
# group kernel (color_group) gouraud_color()'s colours. And the
# lanes texture sampler: the scalar sampler's values bit for bit.
set_source_files_properties(src/raster/rasterize_baseline.cpp src/raster/shadow_lookup_baseline.cpp
  src/raster/phong_run_baseline.cpp src/raster/color_group_baseline.cpp src/texture/sample_lanes_baseline.cpp
  src/shading/textured_lanes_baseline.cpp PROPERTIES
  COMPILE_OPTIONS "-ffp-contract=off")
set_source_files_properties(src/raster/rasterize_avx2.cpp src/raster/shadow_lookup_avx2.cpp
  src/raster/phong_run_avx2.cpp src/raster/color_group_avx2.cpp src/texture/sample_lanes_avx2.cpp
  src/shading/textured_lanes_avx2.cpp PROPERTIES
  COMPILE_OPTIONS "${VALGUS_AVX2_FLAGS};-ffp-contract=off")
set_source_files_properties(src/raster/rasterize_avx512.cpp src/raster/shadow_lookup_avx512.cpp
  src/raster/phong_run_avx512.cpp src/raster/color_group_avx512.cpp src/texture/sample_lanes_avx512.cpp
  src/shading/textured_lanes_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "${VALGUS_AVX2_FLAGS};-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw;-ffp-contract=off")
set_source_files_properties(src/shading/batch_avx512.cpp src/raster/vertex_block_avx512.cpp src/raster/srgb_rows_avx512.cpp
  src/raster/setup_block_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "${VALGUS_AVX2_FLAGS};-mavx512f;-mavx512vl;-mavx512dq;-mavx512bw")
set(VALGUS_PRIVATE_DEPS assimp::assimp nlohmann_json::nlohmann_json PNG::PNG JPEG::JPEG
    OpenEXR::OpenEXR TBB::tbb Freetype::Freetype embree)
target_include_directories(valgus_objects PUBLIC include PRIVATE src)
target_compile_options(valgus_objects PRIVATE -Wall -Wextra)
target_compile_definitions(valgus_objects PUBLIC GLM_FORCE_XYZW_ONLY)
target_link_libraries(valgus_objects PUBLIC glm::glm PRIVATE ${VALGUS_PRIVATE_DEPS})
foreach(lib ${VALGUS_LIBRARIES})
  target_include_directories(${lib} PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                           $<INSTALL_INTERFACE:include>)
  target_compile_definitions(${lib} PUBLIC GLM_FORCE_XYZW_ONLY)
  target_link_libraries(${lib} PUBLIC glm::glm PRIVATE ${VALGUS_PRIVATE_DEPS})
endforeach()

file(GLOB VALGUS_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cpp)
add_executable(valgus_cli ${VALGUS_APP_SOURCES})
set_target_properties(valgus_cli PROPERTIES OUTPUT_NAME valgus)
target_compile_definitions(valgus_cli PRIVATE VALGUS_VERSION="${PROJECT_VERSION}")
include(cmake/install.cmake)
target_include_directories(valgus_cli PRIVATE src)
target_compile_options(valgus_cli PRIVATE -Wall -Wextra)
target_link_libraries(valgus_cli PRIVATE valgus CLI11::CLI11 nlohmann_json::nlohmann_json TBB::tbb SDL2::SDL2)

# The Python module `import valgus` (python/, docs/python.md): the C++ core
# _valgus beside the package's Python files in build/python/valgus, so that
# PYTHONPATH=build/python imports it. The library's objects are
# position-independent (above) so that the module can link them.
find_package(pybind11 CONFIG REQUIRED)
file(GLOB VALGUS_PYTHON_SOURCES CONFIGURE_DEPENDS python/*.cpp)
pybind11_add_module(valgus_python ${VALGUS_PYTHON_SOURCES})
set_target_properties(valgus_python PROPERTIES OUTPUT_NAME _valgus
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/valgus)
target_include_directories(valgus_python PRIVATE src python)
target_compile_options(valgus_python PRIVATE -Wall -Wextra)
target_link_libraries(valgus_python PRIVATE valgus)
file(GLOB VALGUS_PYTHON_FILES CONFIGURE_DEPENDS python/valgus/*.py)
foreach(file ${VALGUS_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${CMAKE_BINARY_DIR}/python/valgus/${name} COPYONLY)
endforeach()
include(cmake/python_install.cmake)

option(VALGUS_TESTS "Build the tests" ON)
if(VALGUS_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE VALGUS_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
  # tests/install/ is a separate project built against the installed package.
  list(FILTER VALGUS_TEST_SOURCES EXCLUDE REGEX "/tests/install/")
  # The viewer's controls and the progress bar are plain code, tested without a window or a render.
  add_executable(valgus_tests ${VALGUS_TEST_SOURCES} src/app/view_controls.cpp src/app/progress_bar.cpp)
  target_include_directories(valgus_tests PRIVATE src tests)
  target_compile_definitions(valgus_tests PRIVATE
    VALGUS_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    VALGUS_BINARY="$<TARGET_FILE:valgus_cli>")
  target_link_libraries(valgus_tests PRIVATE valgus nlohmann_json::nlohmann_json TBB::tbb PNG::PNG JPEG::JPEG GTest::gtest_main)
  # The installed package, used from outside the tree (tests/install/).
  add_test(NAME InstalledPackage.CMakeAndPkgConfig
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check-install.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_SOURCE_DIR} ${Python3_EXECUTABLE})
  set_tests_properties(InstalledPackage.CMakeAndPkgConfig PROPERTIES SKIP_RETURN_CODE 77)
  gtest_discover_tests(valgus_tests DISCOVERY_TIMEOUT 60)
  # `valgus view` under Xvfb (tests/view, pytest): skipped with a message
  # where Xvfb, xdotool or ImageMagick is missing.
  add_test(NAME view_xvfb COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/view)
  # The Python module's tests (tests/python, pytest) against the module just built.
  add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
  # Sanitizer builds: the interpreter is not instrumented, so the runtime the
  # module expects is preloaded into it (the shared one; the commands the test
  # starts carry their own static one and get no LD_PRELOAD). Python frees
  # little at exit by design: LeakSanitizer is off for this process only, the
  # C++ tests check our code for leaks (docs/robustness.md).
  set(VALGUS_PYTHON_TEST_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "VALGUS_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}"
      "VALGUS_BINARY=$<TARGET_FILE:valgus_cli>")
  if(VALGUS_SANITIZERS)
    if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      set(VALGUS_ASAN_RUNTIME_NAME libclang_rt.asan-x86_64.so)
    else()
      set(VALGUS_ASAN_RUNTIME_NAME libasan.so)
    endif()
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${VALGUS_ASAN_RUNTIME_NAME}
                    OUTPUT_VARIABLE VALGUS_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND VALGUS_PYTHON_TEST_ENV "LD_PRELOAD=${VALGUS_ASAN_RUNTIME}"
         "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=0")
  endif()
  set_tests_properties(python_module PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "python tests skipped"
    ENVIRONMENT "${VALGUS_PYTHON_TEST_ENV}")
  # Sanitizer builds: SDL2's X11 and D-Bus back ends leak at exit, partly from
  # modules already unloaded (no library name to suppress by): LeakSanitizer
  # is off for the viewer test only; ASan and UBSan stay on, and the
  # viewer's own code (view_controls) is leak-checked in valgus_tests.
  set(VALGUS_VIEW_TEST_ENV "VALGUS_BINARY=$<TARGET_FILE:valgus_cli>" "VALGUS_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
  if(VALGUS_SANITIZERS)
    list(APPEND VALGUS_VIEW_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:halt_on_error=1:detect_stack_use_after_return=0")
  endif()
  set_tests_properties(view_xvfb PROPERTIES TIMEOUT 300 SKIP_REGULAR_EXPRESSION "viewer tests skipped"
    ENVIRONMENT "${VALGUS_VIEW_TEST_ENV}")
endif()

if(VALGUS_FUZZ)
  add_subdirectory(fuzz)
endif()

option(VALGUS_BENCH "Build the benchmarks and the llvmpipe reference" OFF)
if(VALGUS_BENCH)
  add_subdirectory(bench)
endif()
