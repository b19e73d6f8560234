#pragma once
// Off-screen OpenGL rendering without a window or a display server: an EGL display on Mesa's
// surfaceless platform (llvmpipe on a machine without a GPU), an OpenGL 3.3 core context, and a
// framebuffer object (RGBA8 colour + 24-bit depth, optionally multisampled and resolved) read back
// with glReadPixels. Lambert shading: one directional light plus a fixed ambient term; the ground
// and terrain carry a 1 m grid drawn by the fragment shader.
//
// OSMesa is not used: Mesa removed it in 25.1; EGL surfaceless is what Drake, MuJoCo, Gazebo and
// Open3D use for headless rendering. On one Mesa build the pixels are identical run to run and for
// any number of llvmpipe threads; a Mesa upgrade may change them (regenerate the goldens).
#include <memory>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "app/render/image.hpp"
#include "app/render/scene.hpp"

namespace ptnav::app::render {

// No display or context could be made, or GL failed; the message names the EGL/GL error
// (e.g. "eglInitialize failed: EGL_NOT_INITIALIZED (0x3001)"). `ptnav render` exits with kExitRenderError.
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// What to render into.
struct RenderTarget {
  int width{640};   // [px], 1..8192
  int height{480};  // [px], 1..8192
  int msaa{0};      // samples per pixel (0 or 1: none), clamped to GL_MAX_SAMPLES
  bool operator==(const RenderTarget&) const = default;
};

// The renderer: owns the EGL display, the context, the shader program and the framebuffers.
// Not copyable; not thread-safe (its context is current on the thread that created it; use one
// renderer per thread).
class OffscreenRenderer final {
 public:
  // Creates the display, the context and the program. Throws RenderError.
  OffscreenRenderer();
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Uploads the triangles of `scene` (replacing the previous scene).
  void set_scene(const Scene& scene);
  // Draws the uploaded scene with the world-to-clip matrix `view_proj` and reads it back.
  // Throws RenderError on a GL error or an incomplete framebuffer.
  Image draw(const Eigen::Matrix4d& view_proj, const RenderTarget& target);
  // set_scene + draw.
  Image render(const Scene& scene, const Eigen::Matrix4d& view_proj, const RenderTarget& target);

  const std::string& gl_renderer() const { return gl_renderer_; }  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& gl_version() const { return gl_version_; }    // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"

 private:
  struct Gl;                       // the GL and EGL handles
  std::unique_ptr<Gl> gl_;
  std::string gl_renderer_;
  std::string gl_version_;
};

// "EGL_BAD_DISPLAY (0x3008)" etc. for an EGL error code.
std::string egl_error_name(int code);
// "GL_INVALID_ENUM (0x0500)" etc. for a GL error code.
std::string gl_error_name(unsigned code);

}  // namespace ptnav::app::render
