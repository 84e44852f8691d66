# Run at build time (cmake -P): writes OUT, a C++ source that holds every CSV
# under ROOT as a string, so the library reads no file at run time.
#   cmake -DROOT=<data folder> -DOUT=<file.cpp> -P embed_data.cmake
file(GLOB_RECURSE files RELATIVE "${ROOT}" "${ROOT}/*.csv")
list(SORT files)
set(body "")
foreach(relative IN LISTS files)
  file(READ "${ROOT}/${relative}" text)
  # A raw string needs no escaping; the delimiter cannot occur in a CSV.
  string(APPEND body "    {\"${relative}\", R\"valgus_data(${text})valgus_data\"},\n")
endforeach()
set(source "// Generated from data/ by cmake/embed_data.cmake at build time. Do not edit.
#include \"color/embedded_data.h\"

namespace valgus::detail {

const std::span<const EmbeddedFile> embedded_files() {
  static const EmbeddedFile files[] = {
${body}  };
  return files;
}

}  // namespace valgus::detail
")
# Only rewrite when the text changes, so an unchanged data/ rebuilds nothing.
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
  if(old STREQUAL source)
    return()
  endif()
endif()
file(WRITE "${OUT}" "${source}")
