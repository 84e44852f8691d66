#pragma once
// An off-screen framebuffer: one colour renderbuffer and a 32-bit float depth
// renderbuffer (valgus keeps float depth too, so ties resolve alike); with
// samples > 1 both are multisampled and resolve() blits the colour into a
// one-sample renderbuffer (GL's box-filter resolve, valgus's --msaa).
#include "gl_api.h"

#include <valgus/image.h>

namespace valgus::bench {

class RenderTarget {
 public:
  // colour_format: GL_SRGB8_ALPHA8 for timing (what a display would get),
  // GL_RGBA32F for the agreement image. Throws valgus::Error if incomplete.
  RenderTarget(GLenum colour_format, int width, int height, int samples = 1);
  ~RenderTarget();
  RenderTarget(const RenderTarget&) = delete;
  RenderTarget& operator=(const RenderTarget&) = delete;

  void bind() const;  // as the draw framebuffer, with a matching viewport
  void resolve() const;  // multisampled: into the one-sample copy (part of a timed frame); else nothing
  // Reads a float target back as linear RGB, flipped so that row 0 is the
  // top as in valgus::Image (GL's row 0 is the bottom).
  Image read_linear() const;

 private:
  int width_, height_;
  GLuint framebuffer_ = 0;
  GLuint colour_ = 0;
  GLuint depth_ = 0;
  int samples_;
  GLuint resolved_framebuffer_ = 0;  // multisampled only
  GLuint resolved_colour_ = 0;
};

}  // namespace valgus::bench
