#pragma once
// What every libpng reader and writer here shares: a FILE closed on every
// path, and error callbacks that keep libpng's message and longjmp back to
// the caller's setjmp, where it becomes a valgus::Error.
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <string>

namespace valgus::png_support {

struct File {
  std::FILE* f;
  ~File() {
    if (f) std::fclose(f);
  }
};

// The error pointer given to png_create_*_struct must be a std::string*.
[[noreturn]] inline void on_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  std::longjmp(png_jmpbuf(png), 1);
}

inline void on_warning(png_structp, png_const_charp) {}

}  // namespace valgus::png_support
