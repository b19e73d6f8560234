#include "app/render/offscreen_renderer.hpp"

#include <algorithm>
#include <cstring>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>
#include <fmt/format.h>

namespace ptnav::app::render {

namespace {

// The light: direction towards it (normalised in the shader) and the ambient term.
constexpr float kLightDir[3] = {-0.45f, -0.65f, 1.0f};  // from the south-west, high: the iso view sees lit faces
constexpr float kAmbient = 0.35f;
// The background behind the scene (sky).
constexpr float kBackground[3] = {0.93f, 0.95f, 0.98f};

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_p;
layout(location = 1) in vec3 a_n;
layout(location = 2) in vec3 a_c;
layout(location = 3) in float a_grid;
uniform mat4 u_vp;
out vec3 v_p;
out vec3 v_n;
out vec3 v_c;
out float v_grid;
void main() {
  v_p = a_p; v_n = a_n; v_c = a_c; v_grid = a_grid;
  gl_Position = u_vp * vec4(a_p, 1.0);
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 v_p;
in vec3 v_n;
in vec3 v_c;
in float v_grid;
uniform vec3 u_light;
uniform float u_ambient;
out vec4 o_color;
void main() {
  vec3 n = normalize(v_n);
  if (!gl_FrontFacing) n = -n;  // two-sided: a face seen from behind is lit as its other side
  float diffuse = max(dot(n, normalize(u_light)), 0.0);
  vec3 c = v_c * (u_ambient + (1.0 - u_ambient) * diffuse);
  if (v_grid > 0.5) {  // 1 m grid lines, about one pixel wide at any zoom
    vec2 w = max(fwidth(v_p.xy), vec2(1e-6));
    vec2 d = abs(fract(v_p.xy - 0.5) - 0.5) / w;
    float line = 1.0 - clamp(min(d.x, d.y) - 0.5, 0.0, 1.0);
    c = mix(c, c * 0.72, line);
  }
  o_color = vec4(c, 1.0);
}
)";

std::string fb_status_name(GLenum s) {
  switch (s) {
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    default: return fmt::format("0x{:04X}", s);
  }
}

void check_gl(const char* what) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) throw RenderError(fmt::format("{} failed: {}", what, gl_error_name(e)));
}

GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw RenderError(fmt::format("shader compilation failed: {}", log));
  }
  return s;
}

}  // namespace

std::string egl_error_name(int code) {
  const char* n = "unknown EGL error";
  switch (code) {
    case EGL_SUCCESS: n = "EGL_SUCCESS"; break;
    case EGL_NOT_INITIALIZED: n = "EGL_NOT_INITIALIZED"; break;
    case EGL_BAD_ACCESS: n = "EGL_BAD_ACCESS"; break;
    case EGL_BAD_ALLOC: n = "EGL_BAD_ALLOC"; break;
    case EGL_BAD_ATTRIBUTE: n = "EGL_BAD_ATTRIBUTE"; break;
    case EGL_BAD_CONFIG: n = "EGL_BAD_CONFIG"; break;
    case EGL_BAD_CONTEXT: n = "EGL_BAD_CONTEXT"; break;
    case EGL_BAD_CURRENT_SURFACE: n = "EGL_BAD_CURRENT_SURFACE"; break;
    case EGL_BAD_DISPLAY: n = "EGL_BAD_DISPLAY"; break;
    case EGL_BAD_MATCH: n = "EGL_BAD_MATCH"; break;
    case EGL_BAD_NATIVE_PIXMAP: n = "EGL_BAD_NATIVE_PIXMAP"; break;
    case EGL_BAD_NATIVE_WINDOW: n = "EGL_BAD_NATIVE_WINDOW"; break;
    case EGL_BAD_PARAMETER: n = "EGL_BAD_PARAMETER"; break;
    case EGL_BAD_SURFACE: n = "EGL_BAD_SURFACE"; break;
    case EGL_CONTEXT_LOST: n = "EGL_CONTEXT_LOST"; break;
    default: break;
  }
  return fmt::format("{} (0x{:04X})", n, code);
}

std::string gl_error_name(unsigned code) {
  const char* n = "unknown GL error";
  switch (code) {
    case GL_NO_ERROR: n = "GL_NO_ERROR"; break;
    case GL_INVALID_ENUM: n = "GL_INVALID_ENUM"; break;
    case GL_INVALID_VALUE: n = "GL_INVALID_VALUE"; break;
    case GL_INVALID_OPERATION: n = "GL_INVALID_OPERATION"; break;
    case GL_INVALID_FRAMEBUFFER_OPERATION: n = "GL_INVALID_FRAMEBUFFER_OPERATION"; break;
    case GL_OUT_OF_MEMORY: n = "GL_OUT_OF_MEMORY"; break;
    default: break;
  }
  return fmt::format("{} (0x{:04X})", n, code);
}

struct OffscreenRenderer::Gl {
  EGLDisplay dpy{EGL_NO_DISPLAY};
  EGLContext ctx{EGL_NO_CONTEXT};
  GLuint program{0}, vao{0}, vbo{0};
  GLint u_vp{-1}, u_light{-1}, u_ambient{-1};
  GLsizei vertex_count{0};
  // framebuffers: `ms` (multisampled, when msaa > 1) resolved into `fb`
  RenderTarget target{0, 0, -1};
  GLuint fb{0}, fb_color{0}, fb_depth{0};
  GLuint ms{0}, ms_color{0}, ms_depth{0};
  int samples{0};

  void free_framebuffers() {
    for (GLuint* f : {&fb, &ms}) if (*f) glDeleteFramebuffers(1, f), *f = 0;
    for (GLuint* r : {&fb_color, &fb_depth, &ms_color, &ms_depth}) if (*r) glDeleteRenderbuffers(1, r), *r = 0;
  }
};

OffscreenRenderer::OffscreenRenderer() : gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  // display: Mesa's surfaceless platform (no X11, no Wayland, no env vars), else the default display
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const bool surfaceless = client_ext && std::strstr(client_ext, "EGL_MESA_platform_surfaceless");
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (surfaceless && get_platform_display) {
    g.dpy = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  } else {
    g.dpy = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  }
  if (g.dpy == EGL_NO_DISPLAY)
    throw RenderError(fmt::format("no EGL display (surfaceless platform {}): {}",
                                  surfaceless ? "offered" : "not offered", egl_error_name(eglGetError())));
  EGLint major = 0, minor = 0;
  if (!eglInitialize(g.dpy, &major, &minor))
    throw RenderError(fmt::format("eglInitialize failed: {}", egl_error_name(eglGetError())));
  // config and context: desktop OpenGL 3.3 core
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8,
                                   EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24,
                                   EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint n_configs = 0;
  if (!eglChooseConfig(g.dpy, config_attribs, &config, 1, &n_configs) || n_configs < 1)
    throw RenderError(fmt::format("eglChooseConfig found no RGBA8/depth24 OpenGL config: {}", egl_error_name(eglGetError())));
  if (!eglBindAPI(EGL_OPENGL_API))
    throw RenderError(fmt::format("eglBindAPI(EGL_OPENGL_API) failed: {}", egl_error_name(eglGetError())));
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  g.ctx = eglCreateContext(g.dpy, config, EGL_NO_CONTEXT, ctx_attribs);
  if (g.ctx == EGL_NO_CONTEXT)
    throw RenderError(fmt::format("eglCreateContext (OpenGL 3.3 core) failed: {}", egl_error_name(eglGetError())));
  if (!eglMakeCurrent(g.dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, g.ctx))
    throw RenderError(fmt::format("eglMakeCurrent (surfaceless) failed: {}", egl_error_name(eglGetError())));
  const auto str = [](GLenum e) {
    const auto* s = reinterpret_cast<const char*>(glGetString(e));
    return std::string(s ? s : "?");
  };
  gl_renderer_ = str(GL_RENDERER);
  gl_version_ = str(GL_VERSION);

  // program
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader), fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  g.program = glCreateProgram();
  glAttachShader(g.program, vs);
  glAttachShader(g.program, fs);
  glLinkProgram(g.program);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(g.program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048] = {};
    glGetProgramInfoLog(g.program, sizeof log, nullptr, log);
    throw RenderError(fmt::format("shader link failed: {}", log));
  }
  g.u_vp = glGetUniformLocation(g.program, "u_vp");
  g.u_light = glGetUniformLocation(g.program, "u_light");
  g.u_ambient = glGetUniformLocation(g.program, "u_ambient");

  // vertex layout (Vertex: p, n, c, grid)
  glGenVertexArrays(1, &g.vao);
  glGenBuffers(1, &g.vbo);
  glBindVertexArray(g.vao);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  const auto stride = static_cast<GLsizei>(sizeof(Vertex));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, p)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, n)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, c)));
  glEnableVertexAttribArray(3);
  glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(Vertex, grid)));
  check_gl("vertex setup");
}

OffscreenRenderer::~OffscreenRenderer() {
  Gl& g = *gl_;
  if (g.ctx != EGL_NO_CONTEXT) {
    eglMakeCurrent(g.dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, g.ctx);
    g.free_framebuffers();
    if (g.vbo) glDeleteBuffers(1, &g.vbo);
    if (g.vao) glDeleteVertexArrays(1, &g.vao);
    if (g.program) glDeleteProgram(g.program);
    eglMakeCurrent(g.dpy, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(g.dpy, g.ctx);
  }
  // eglTerminate is not called: the display is shared per process, and terminating unloads the
  // Mesa driver, which LeakSanitizer then reports as a leak.
}

void OffscreenRenderer::set_scene(const Scene& scene) {
  Gl& g = *gl_;
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(scene.vertices.size() * sizeof(Vertex)),
               scene.vertices.data(), GL_STATIC_DRAW);
  g.vertex_count = static_cast<GLsizei>(scene.vertices.size());
  check_gl("uploading the scene");
}

Image OffscreenRenderer::draw(const Eigen::Matrix4d& view_proj, const RenderTarget& target) {
  Gl& g = *gl_;
  if (target.width < 1 || target.height < 1 || target.width > 8192 || target.height > 8192)
    throw std::invalid_argument(fmt::format("image size {}x{}: each side must be 1..8192 pixels", target.width, target.height));
  // framebuffers (re)made when the target changes
  if (!(g.target == target)) {
    g.free_framebuffers();
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    g.samples = target.msaa > 1 ? std::min(target.msaa, static_cast<int>(max_samples)) : 0;
    const auto make = [&](GLuint* fb, GLuint* color, GLuint* depth, int samples) {
      glGenFramebuffers(1, fb);
      glBindFramebuffer(GL_FRAMEBUFFER, *fb);
      glGenRenderbuffers(1, color);
      glBindRenderbuffer(GL_RENDERBUFFER, *color);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, target.width, target.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, *color);
      glGenRenderbuffers(1, depth);
      glBindRenderbuffer(GL_RENDERBUFFER, *depth);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, target.width, target.height);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, *depth);
      const GLenum st = glCheckFramebufferStatus(GL_FRAMEBUFFER);
      if (st != GL_FRAMEBUFFER_COMPLETE)
        throw RenderError(fmt::format("framebuffer {}x{} ({} samples) incomplete: {}", target.width, target.height,
                                      samples, fb_status_name(st)));
    };
    make(&g.fb, &g.fb_color, &g.fb_depth, 0);
    if (g.samples > 1) make(&g.ms, &g.ms_color, &g.ms_depth, g.samples);
    check_gl("creating the framebuffer");
    g.target = target;
  }

  // draw
  glBindFramebuffer(GL_FRAMEBUFFER, g.samples > 1 ? g.ms : g.fb);
  glViewport(0, 0, target.width, target.height);
  glClearColor(kBackground[0], kBackground[1], kBackground[2], 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  glUseProgram(g.program);
  const Eigen::Matrix4f vp = view_proj.cast<float>();
  glUniformMatrix4fv(g.u_vp, 1, GL_FALSE, vp.data());  // Eigen is column-major, as GL expects
  glUniform3fv(g.u_light, 1, kLightDir);
  glUniform1f(g.u_ambient, kAmbient);
  glBindVertexArray(g.vao);
  glDrawArrays(GL_TRIANGLES, 0, g.vertex_count);
  check_gl("drawing");

  // resolve and read back (GL's rows run bottom-up)
  if (g.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, g.ms);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, g.fb);
    glBlitFramebuffer(0, 0, target.width, target.height, 0, 0, target.width, target.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, g.fb);
  Image img;
  img.width = target.width;
  img.height = target.height;
  const std::size_t row = static_cast<std::size_t>(target.width) * 3;
  std::vector<std::uint8_t> raw(row * static_cast<std::size_t>(target.height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, target.width, target.height, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  check_gl("glReadPixels");
  img.rgb.resize(raw.size());
  for (int y = 0; y < target.height; ++y)
    std::memcpy(img.rgb.data() + static_cast<std::size_t>(y) * row,
                raw.data() + static_cast<std::size_t>(target.height - 1 - y) * row, row);
  return img;
}

Image OffscreenRenderer::render(const Scene& scene, const Eigen::Matrix4d& view_proj, const RenderTarget& target) {
  set_scene(scene);
  return draw(view_proj, target);
}

}  // namespace ptnav::app::render
