// The viewer's window and event loop (view_window.h).
//
// The loop renders only when something changed (camera, settings, size, a
// reload) and otherwise sleeps in SDL_WaitEventTimeout, waking every
// kPollMs to poll the watched files. The ray tracer is progressive: while
// the camera is still it keeps `dirty_` set and renders the next pass (1, 4,
// 16, ... samples per pixel up to --spp; wait timeout 0 in between, so input
// is handled after every pass), and any camera, setting, size or scene change
// restarts at one sample. The rasterizer finishes a frame in one pass.
#include "app/view_window.h"

#include "app/raster_shadows.h"
#include "app/view_controls.h"
#include "app/view_overlay.h"
#include "app/view_watch.h"

#include <valgus/error.h>
#include <valgus/render.h>
#include <valgus/scene_io.h>
#include <valgus/trace.h>

#include <SDL.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>

namespace valgus::app {
namespace {

constexpr Uint32 kPollMs = 200;
constexpr float kDragDegreesPerPixel = 0.3f, kKeyDegrees = 5, kKeyPan = 0.05f, kZoomStep = 0.9f;

constexpr const char* kNoDisplayHint = " (set DISPLAY or WAYLAND_DISPLAY, or run under xvfb-run)";

// On X11 and Wayland systems an unset DISPLAY and WAYLAND_DISPLAY means no
// display; checking first also keeps SDL's Wayland probe from printing
// lines of its own.
void require_display() {
#if defined(__linux__) || defined(__FreeBSD__)
  const auto set = [](const char* name) { return std::getenv(name) && *std::getenv(name); };
  if (!set("DISPLAY") && !set("WAYLAND_DISPLAY") && !set("SDL_VIDEODRIVER")) {
    throw Error(std::string("view: cannot open a window: no display") + kNoDisplayHint);
  }
#endif
}

Scene load_any(const std::string& input) {
  return is_model_file(input) ? load_model_scene(input) : load_scene(input);
}

nlohmann::json camera_json(const Camera& c) {
  const auto v = [](const glm::vec3& p) { return nlohmann::json::array({p.x, p.y, p.z}); };
  return {{"eye", v(c.eye)}, {"target", v(c.target)}, {"up", v(c.up)},
          {"fov_y", c.fov_y_deg}, {"near", c.near}, {"far", c.far}};
}

class Viewer {
 public:
  explicit Viewer(const ViewArgs& args) : args_(args) {
    screenshot_ = args.screenshot.empty() ? std::filesystem::path(args.input).stem().string() + "-view.png"
                                          : args.screenshot;
    image_format(screenshot_);  // a bad extension is misuse, found before any window
    require_display();
    if (SDL_Init(SDL_INIT_VIDEO) != 0) {
      throw Error(std::string("view: cannot open a window: ") + SDL_GetError() + kNoDisplayHint);
    }
    // Without a display SDL falls back to a window nobody can see; that is
    // an error unless the user asked for it by name.
    const std::string driver = SDL_GetCurrentVideoDriver() ? SDL_GetCurrentVideoDriver() : "";
    if ((driver == "offscreen" || driver == "dummy") && !std::getenv("SDL_VIDEODRIVER")) {
      SDL_Quit();
      throw Error(std::string("view: cannot open a window: no display") + kNoDisplayHint);
    }
    load();
    const int w = scene_ ? scene_->shown().width : 640, h = scene_ ? scene_->shown().height : 480;
    window_ = SDL_CreateWindow("valgus view", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, w, h,
                               SDL_WINDOW_RESIZABLE | SDL_WINDOW_ALLOW_HIGHDPI);
    if (window_) sdl_renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_PRESENTVSYNC);
    if (!window_ || !sdl_renderer_) {
      const std::string why = SDL_GetError();
      close();
      throw Error("view: cannot open a window: " + why);
    }
    SDL_SetHint(SDL_HINT_RENDER_SCALE_QUALITY, "nearest");
    // HiDPI: one image pixel per display pixel. Where a point is several
    // pixels, shrink the window in points so that it opens at the image size.
    int pw, ph;
    SDL_GetRendererOutputSize(sdl_renderer_, &pw, &ph);
    if (pw > w) {
      scale_ = static_cast<float>(pw) / w;
      SDL_SetWindowSize(window_, std::max(1, static_cast<int>(w / scale_ + 0.5f)),
                        std::max(1, static_cast<int>(h / scale_ + 0.5f)));
    }
    resized();
    if (!scene_) frame_ = SrgbImage(width_, height_);
  }

  ~Viewer() { close(); }

  void run() {
    for (bool running = true; running;) {
      if (dirty_ && scene_) {
        try {
          draw();
        } catch (const Error& e) {  // e.g. shadow maps over the memory limit: shown, not fatal
          error_ = e.what();
          dirty_ = false;
          present_ = true;
        }
      }
      if (present_) show();
      SDL_Event event;
      // A progressive pass to come: only look at the events between passes.
      if (SDL_WaitEventTimeout(&event, dirty_ && scene_ ? 0 : kPollMs)) {
        do running = handle(event) && running;
        while (SDL_PollEvent(&event));
      }
      if (SDL_GetTicks() - last_poll_ >= kPollMs) {
        last_poll_ = SDL_GetTicks();
        if (watch_->changed()) load();
      }
    }
  }

 private:
  void close() {
    if (texture_) SDL_DestroyTexture(texture_);
    if (sdl_renderer_) SDL_DestroyRenderer(sdl_renderer_);
    if (window_) SDL_DestroyWindow(window_);
    texture_ = nullptr;
    sdl_renderer_ = nullptr;
    window_ = nullptr;
    SDL_Quit();
  }

  // (Re)loads the scene; on failure keeps the last good scene and frame and
  // shows the error. The user's camera and settings survive a reload.
  void load() {
    watch_ = std::make_unique<FileWatch>(watched_files(args_.input));
    try {
      Scene loaded = load_any(args_.input);
      const std::optional<Camera> camera = scene_ ? std::optional(scene_->shown().camera) : std::nullopt;
      scene_ = std::make_unique<ViewScene>(std::move(loaded));
      if (camera) scene_->set_camera(*camera);
      if (width_) scene_->set_size(width_, height_);
      scene_->apply(settings_);
      error_.clear();
      restart();
    } catch (const Error& e) {
      error_ = e.what();
    } catch (const std::exception& e) {
      error_ = args_.input + ": " + e.what();
    }
    present_ = true;
  }

  void resized() {
    SDL_GetRendererOutputSize(sdl_renderer_, &width_, &height_);
    if (scene_) scene_->set_size(width_, height_);
    restart();
  }

  bool ray() const { return args_.renderer == "ray"; }

  // Something shown changed: the next frame starts over (the ray tracer at
  // one sample per pixel, the rasterizer's shadows rebuilt for the lights).
  void restart() {
    dirty_ = true;
    pass_spp_ = 0;
    renderer_.reset();
  }

  void draw() {
    const auto start = std::chrono::steady_clock::now();
    const Scene& scene = scene_->shown();
    if (ray()) {
      // TraceOptions are fixed at construction: one tracer per pass (its
      // Embree scene is rebuilt, a small cost beside the pass itself).
      TraceOptions options;
      options.threads = args_.threads;
      options.all_shadows = shadows_;
      options.samples_per_pixel = next_pass_spp(pass_spp_, args_.spp);
      RayTracer(options).render(scene, linear_);
      frame_ = to_srgb(linear_);
      pass_spp_ = options.samples_per_pixel;
      triangles_ = 0;
      for (const Object& o : scene.objects) triangles_ += scene.meshes[o.mesh].triangles.size();
    } else {
      // The rasterizer's shadows as `render` makes them (the file's lights
      // with "shadows", all of them after H; its shadow method).
      if (!renderer_) {
        raster_shadows_ = raster_shadows({shadows_, "", 0, 16, args_.threads}, scene, LoadOptions{});
        renderer_ = std::make_unique<Renderer>(RenderOptions{args_.threads, raster_shadows_.get()});
      }
      raster_shadows_.update(scene);
      RenderStats stats;
      renderer_->render(scene, frame_, &stats);
      triangles_ = stats.triangles_in;
    }
    frame_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    dirty_ = ray() && pass_spp_ < args_.spp;  // refine while nothing changes
    present_ = true;
  }

  void show() {
    const SrgbImage shown = error_.empty() ? SrgbImage() : with_error_banner(frame_, error_, scale_);
    const SrgbImage& pixels = error_.empty() ? frame_ : shown;
    if (!texture_ || texture_w_ != pixels.width || texture_h_ != pixels.height) {
      if (texture_) SDL_DestroyTexture(texture_);
      texture_ = SDL_CreateTexture(sdl_renderer_, SDL_PIXELFORMAT_RGB24, SDL_TEXTUREACCESS_STREAMING, pixels.width,
                                   pixels.height);
      texture_w_ = pixels.width;
      texture_h_ = pixels.height;
    }
    SDL_UpdateTexture(texture_, nullptr, pixels.rgb.data(), pixels.width * 3);
    SDL_RenderClear(sdl_renderer_);
    SDL_RenderCopy(sdl_renderer_, texture_, nullptr, nullptr);
    SDL_RenderPresent(sdl_renderer_);
    SDL_SetWindowTitle(window_, title().c_str());
    present_ = false;
  }

  std::string title() const {
    std::string t = "valgus view: " + std::filesystem::path(args_.input).filename().string();
    if (!error_.empty()) return t + " | ERROR: " + error_;
    t += " | shading " + (settings_.shading ? shading_name(*settings_.shading) : std::string("file"));
    t += " | model " + (settings_.model ? model_name(*settings_.model) : std::string("file"));
    t += " | outlines " + std::string(!settings_.outlines ? "file" : *settings_.outlines ? "on" : "off");
    t += std::string(" | shadows ") + (shadows_ ? "all" : "file");
    if (ray()) t += " | ray " + std::to_string(pass_spp_) + "/" + std::to_string(args_.spp) + " spp";
    if (scene_ && scene_->light_count()) {
      t += " | lights";
      for (std::size_t i = 0; i < scene_->light_count(); ++i) {
        const bool off = i < settings_.light_off.size() && settings_.light_off[i];
        t += (off ? " -" : " ") + std::to_string(i + 1);
      }
    }
    char stats[96];
    std::snprintf(stats, sizeof stats, " | %.1f ms | %llu triangles", frame_ms_,
                  static_cast<unsigned long long>(triangles_));
    return t + stats;
  }

  void move(const Camera& camera) {
    scene_->set_camera(camera);
    dirty_ = true;
    pass_spp_ = 0;  // the shadows stay (they follow the camera themselves)
  }

  void change_settings() {
    scene_->apply(settings_);
    restart();
  }

  // The displayed frame is what `valgus render` writes for this camera and
  // size: the same Renderer into the same 8-bit target (or the same traced
  // float image), the same writer.
  void screenshot() {
    try {
      if (ray()) write_image(screenshot_, linear_);
      else write_image(screenshot_, frame_);
      const Scene& s = scene_->shown();
      nlohmann::json line = {{"screenshot", screenshot_}, {"width", s.width}, {"height", s.height},
                             {"camera", camera_json(s.camera)}, {"shadows", shadows_ ? "all" : "file"}};
      if (ray()) line["spp"] = pass_spp_;  // render --renderer ray --spp N gives the same bytes
      std::printf("%s\n", line.dump().c_str());
      std::fflush(stdout);
    } catch (const Error& e) {
      error_ = e.what();
      present_ = true;
    }
  }

  bool handle_key(const SDL_KeyboardEvent& key) {
    const Camera& c = scene_->shown().camera;
    const bool shift = key.keysym.mod & KMOD_SHIFT;
    switch (key.keysym.sym) {
      case SDLK_ESCAPE: case SDLK_q: return false;
      case SDLK_LEFT: move(shift ? pan(c, -kKeyPan, 0) : orbit(c, -kKeyDegrees, 0)); break;
      case SDLK_RIGHT: move(shift ? pan(c, kKeyPan, 0) : orbit(c, kKeyDegrees, 0)); break;
      case SDLK_UP: move(shift ? pan(c, 0, kKeyPan) : orbit(c, 0, kKeyDegrees)); break;
      case SDLK_DOWN: move(shift ? pan(c, 0, -kKeyPan) : orbit(c, 0, -kKeyDegrees)); break;
      case SDLK_PLUS: case SDLK_EQUALS: case SDLK_KP_PLUS: case SDLK_PAGEUP: move(zoom(c, kZoomStep)); break;
      case SDLK_MINUS: case SDLK_KP_MINUS: case SDLK_PAGEDOWN: move(zoom(c, 1 / kZoomStep)); break;
      case SDLK_r: move(scene_->file_camera()); break;
      case SDLK_s: settings_.shading = next_shading(settings_.shading); change_settings(); break;
      case SDLK_m: settings_.model = next_model(settings_.model); change_settings(); break;
      case SDLK_p: case SDLK_F12: screenshot(); break;
      case SDLK_o: settings_.outlines = next_outlines(settings_.outlines); change_settings(); break;
      case SDLK_h:
        shadows_ = !shadows_;
        restart();
        break;
      default:
        if (key.keysym.sym >= SDLK_1 && key.keysym.sym <= SDLK_9) {
          const std::size_t i = key.keysym.sym - SDLK_1;
          if (i < scene_->light_count()) {
            settings_.light_off.resize(scene_->light_count());
            settings_.light_off[i] = !settings_.light_off[i];
            change_settings();
          }
        }
    }
    return true;
  }

  bool handle(const SDL_Event& e) {
    if (e.type == SDL_QUIT) return false;
    if (e.type == SDL_WINDOWEVENT) {
      if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) resized();
      if (e.window.event == SDL_WINDOWEVENT_EXPOSED) present_ = true;
      return true;
    }
    if (!scene_) return e.type != SDL_KEYDOWN || (e.key.keysym.sym != SDLK_ESCAPE && e.key.keysym.sym != SDLK_q);
    if (e.type == SDL_KEYDOWN) return handle_key(e.key);
    if (e.type == SDL_MOUSEMOTION && e.motion.state) {
      const Camera& c = scene_->shown().camera;
      const bool panning = (e.motion.state & (SDL_BUTTON_MMASK | SDL_BUTTON_RMASK)) ||
                           (SDL_GetModState() & KMOD_SHIFT);
      // Window coordinates are points; the pan follows the pointer.
      int wh;
      SDL_GetWindowSize(window_, nullptr, &wh);
      if (panning) move(pan(c, -e.motion.xrel / float(wh), e.motion.yrel / float(wh)));
      else move(orbit(c, -e.motion.xrel * kDragDegreesPerPixel, e.motion.yrel * kDragDegreesPerPixel));
    }
    if (e.type == SDL_MOUSEWHEEL && e.wheel.y) move(zoom(scene_->shown().camera, std::pow(kZoomStep, e.wheel.y)));
    return true;
  }

  ViewArgs args_;
  std::string screenshot_;
  SDL_Window* window_ = nullptr;
  SDL_Renderer* sdl_renderer_ = nullptr;
  SDL_Texture* texture_ = nullptr;
  int texture_w_ = 0, texture_h_ = 0;
  int width_ = 0, height_ = 0;  // the drawable, in pixels
  float scale_ = 1;             // pixels per point
  std::unique_ptr<ViewScene> scene_;
  std::unique_ptr<FileWatch> watch_;
  ViewSettings settings_;
  RasterShadows raster_shadows_;        // raster: made with renderer_, which points at them
  std::unique_ptr<Renderer> renderer_;  // raster; remade by restart()
  int pass_spp_ = 0;                    // ray: samples per pixel of the frame shown (0: none yet)
  bool shadows_ = false;  // every light casts shadows (else the file's `shadows`), as render --shadows
  Image linear_;     // ray: the traced frame, linear
  SrgbImage frame_;  // the last good frame
  std::string error_;
  bool dirty_ = true, present_ = true;
  Uint32 last_poll_ = 0;
  double frame_ms_ = 0;
  std::uint64_t triangles_ = 0;
};

}  // namespace

void run_viewer(const ViewArgs& args) { Viewer(args).run(); }

}  // namespace valgus::app
