#include "gl_target.h"

#include <valgus/error.h>

#include <string>
#include <vector>

namespace valgus::bench {

RenderTarget::RenderTarget(GLenum colour_format, int width, int height, int samples)
    : width_(width), height_(height), samples_(samples) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width < 1 || height < 1 || width > max_size || height > max_size)
    throw Error("OpenGL: a " + std::to_string(width) + "x" + std::to_string(height) +
                " framebuffer is outside what llvmpipe allows (1.." + std::to_string(max_size) + ")");
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (samples > max_samples)
    throw Error("OpenGL: " + std::to_string(samples) + " samples asked, the renderer offers at most " +
                std::to_string(max_samples));
  // GL_SAMPLES is a minimum: llvmpipe gives exactly 4 (its only count).
  const auto storage = [&](GLenum format) {
    if (samples > 1)
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
    else
      glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  };
  glGenRenderbuffers(1, &colour_);
  glBindRenderbuffer(GL_RENDERBUFFER, colour_);
  storage(colour_format);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  storage(GL_DEPTH_COMPONENT32F);
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error("OpenGL: framebuffer incomplete (glCheckFramebufferStatus " + std::to_string(status) + ")");
  if (samples > 1) {
    glGenRenderbuffers(1, &resolved_colour_);
    glBindRenderbuffer(GL_RENDERBUFFER, resolved_colour_);
    glRenderbufferStorage(GL_RENDERBUFFER, colour_format, width, height);
    glGenFramebuffers(1, &resolved_framebuffer_);
    glBindFramebuffer(GL_FRAMEBUFFER, resolved_framebuffer_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolved_colour_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("OpenGL: resolve framebuffer incomplete");
  }
}

void RenderTarget::resolve() const {
  if (samples_ <= 1) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolved_framebuffer_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

RenderTarget::~RenderTarget() {
  if (resolved_framebuffer_) glDeleteFramebuffers(1, &resolved_framebuffer_);
  if (resolved_colour_) glDeleteRenderbuffers(1, &resolved_colour_);
  glDeleteFramebuffers(1, &framebuffer_);
  glDeleteRenderbuffers(1, &colour_);
  glDeleteRenderbuffers(1, &depth_);
}

void RenderTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
}

Image RenderTarget::read_linear() const {
  std::vector<float> rgba(static_cast<size_t>(width_) * height_ * 4);
  resolve();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, samples_ > 1 ? resolved_framebuffer_ : framebuffer_);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, rgba.data());
  Image image(width_, height_);
  for (int y = 0; y < height_; ++y) {
    const float* row = &rgba[static_cast<size_t>(height_ - 1 - y) * width_ * 4];
    for (int x = 0; x < width_; ++x) image.at(x, y) = {row[4 * x], row[4 * x + 1], row[4 * x + 2]};
  }
  return image;
}

}  // namespace valgus::bench
