// OSMesa renderer: one context per Renderer, an FBO (RGBA8 + DEPTH32F), cached vertex buffers per
// mesh address, a GLSL 3.30 core program with flat Lambert shading from screen-space derivatives.
#define GL_GLEXT_PROTOTYPES 1
#include "render/renderer.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include <cmath>
#include <sstream>
#include <unordered_map>

#include "common/error.h"

namespace kittwin::render {

// One mesh's buffers on the GPU (Renderer::Impl's cache holds them, so not file-local).
struct MeshBuffers {
  GLuint vao = 0, vbo = 0, ebo = 0;
  GLsizei index_count = 0;
  size_t n_vertices = 0, n_triangles = 0;
  double signature = 0;
};

namespace {

const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 p_M;
uniform mat4 X_CM;
uniform mat4 P;
out vec3 p_C;
void main() {
  vec4 pc = X_CM * vec4(p_M, 1.0);
  p_C = pc.xyz;
  gl_Position = P * pc;
}
)";

const char* kFragmentShader = R"(#version 330 core
in vec3 p_C;
uniform vec3 albedo;
uniform float ambient;
out vec4 colour;
void main() {
  vec3 n = cross(dFdx(p_C), dFdy(p_C));
  float len = length(n);
  float c = len > 0.0 ? abs(dot(n / len, normalize(-p_C))) : 1.0;
  // Alpha marks front faces (1) and back faces (0): the camera-inside-a-mesh check.
  colour = vec4(albedo * (ambient + (1.0 - ambient) * c), gl_FrontFacing ? 1.0 : 0.0);
}
)";

GLuint Compile(GLenum kind, const char* source) {
  GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(shader, sizeof(log), nullptr, log);
    throw RuntimeFailure(std::string("renderer: shader compile failed: ") + log);
  }
  return shader;
}

bool Finite(const Pose& X) { return X.matrix().allFinite(); }

bool IsRigid(const Pose& X) {
  const Eigen::Matrix3d R = X.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-6 &&
         std::abs(R.determinant() - 1.0) < 1e-6;
}

// A cheap content signature (sizes plus a sample of vertices) that catches a different mesh
// reusing a freed mesh's address in the common cases; meshes are documented as static.
double Signature(const geometry::TriangleMesh& m) {
  double s = static_cast<double>(m.vertices.size()) * 1e-3 + m.triangles.size();
  const size_t n = m.vertices.size();
  const size_t step = std::max<size_t>(1, n / 16);
  for (size_t i = 0; i < n; i += step)
    s += m.vertices[i].dot(Eigen::Vector3d(1.0, 3.1, 7.7)) * (i + 1);
  return s;
}

}  // namespace

struct Renderer::Impl {
  OSMesaContext ctx = nullptr;
  uint8_t dummy[4 * 4 * 4] = {};
  GLuint program = 0;
  GLint loc_X_CM = -1, loc_P = -1, loc_albedo = -1, loc_ambient = -1;
  GLuint fbo = 0, colour_rb = 0, depth_rb = 0;
  int fbo_w = 0, fbo_h = 0;
  std::unordered_map<const geometry::TriangleMesh*, MeshBuffers> cache;
  std::vector<uint8_t> rgba;

  void MakeCurrent() {
    if (OSMesaGetCurrentContext() == ctx) return;
    if (!OSMesaMakeCurrent(ctx, dummy, GL_UNSIGNED_BYTE, 4, 4))
      throw RuntimeFailure("renderer: OSMesaMakeCurrent failed");
  }

  void EnsureFbo(int w, int h) {
    if (w == fbo_w && h == fbo_h) return;
    if (fbo == 0) {
      glGenFramebuffers(1, &fbo);
      glGenRenderbuffers(1, &colour_rb);
      glGenRenderbuffers(1, &depth_rb);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw RuntimeFailure("renderer: framebuffer incomplete at " + std::to_string(w) + "x" +
                           std::to_string(h));
    fbo_w = w;
    fbo_h = h;
  }

  const MeshBuffers& Buffers(const geometry::TriangleMesh* mesh) {
    const double sig = Signature(*mesh);
    auto it = cache.find(mesh);
    if (it != cache.end()) {
      const MeshBuffers& b = it->second;
      if (b.n_vertices == mesh->vertices.size() && b.n_triangles == mesh->triangles.size() &&
          b.signature == sig)
        return b;
      Release(it->second);
      cache.erase(it);
    }
    const int nv = static_cast<int>(mesh->vertices.size());
    std::vector<float> pos;
    pos.reserve(3 * mesh->vertices.size());
    for (const auto& v : mesh->vertices) {
      if (!v.allFinite()) throw InputError("renderer: mesh has a non-finite vertex");
      pos.push_back(static_cast<float>(v.x()));
      pos.push_back(static_cast<float>(v.y()));
      pos.push_back(static_cast<float>(v.z()));
    }
    std::vector<uint32_t> idx;
    idx.reserve(3 * mesh->triangles.size());
    for (const auto& t : mesh->triangles) {
      for (int k = 0; k < 3; ++k) {
        if (t[k] < 0 || t[k] >= nv)
          throw InputError("renderer: mesh triangle index " + std::to_string(t[k]) +
                           " out of range (" + std::to_string(nv) + " vertices)");
        idx.push_back(static_cast<uint32_t>(t[k]));
      }
    }
    MeshBuffers b;
    glGenVertexArrays(1, &b.vao);
    glBindVertexArray(b.vao);
    glGenBuffers(1, &b.vbo);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    glBufferData(GL_ARRAY_BUFFER, pos.size() * sizeof(float), pos.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glGenBuffers(1, &b.ebo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, idx.size() * sizeof(uint32_t), idx.data(),
                 GL_STATIC_DRAW);
    glBindVertexArray(0);
    b.index_count = static_cast<GLsizei>(idx.size());
    b.n_vertices = mesh->vertices.size();
    b.n_triangles = mesh->triangles.size();
    b.signature = sig;
    return cache.emplace(mesh, b).first->second;
  }

  static void Release(MeshBuffers& b) {
    glDeleteBuffers(1, &b.vbo);
    glDeleteBuffers(1, &b.ebo);
    glDeleteVertexArrays(1, &b.vao);
  }
};

void CheckView(const Pose& X_WC, const CameraIntrinsics& K) {
  if (K.width <= 0 || K.height <= 0)
    throw InputError("renderer: image size " + std::to_string(K.width) + "x" +
                     std::to_string(K.height) + " must be positive");
  if (K.width > 8192 || K.height > 8192)
    throw InputError("renderer: image size " + std::to_string(K.width) + "x" +
                     std::to_string(K.height) + " exceeds 8192");
  if (!(std::isfinite(K.fx) && std::isfinite(K.fy) && K.fx > 0 && K.fy > 0))
    throw InputError("renderer: focal lengths fx=" + std::to_string(K.fx) +
                     " fy=" + std::to_string(K.fy) + " must be positive and finite");
  if (!(std::isfinite(K.cx) && std::isfinite(K.cy)))
    throw InputError("renderer: principal point is not finite");
  if (!Finite(X_WC)) throw InputError("renderer: camera pose X_WC is not finite");
  if (!IsRigid(X_WC)) throw InputError("renderer: camera pose X_WC is not a rigid transform");
}

Eigen::Matrix4d ProjectionFromIntrinsics(const CameraIntrinsics& K, double n, double f) {
  const double W = K.width, H = K.height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * K.fx / W;
  P(0, 2) = (2.0 * K.cx + 1.0) / W - 1.0;
  P(1, 1) = 2.0 * K.fy / H;
  P(1, 2) = (2.0 * K.cy + 1.0) / H - 1.0;
  P(2, 2) = (f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = 1.0;
  return P;
}

Renderer::Renderer(RenderOptions options) : options_(options), impl_(std::make_unique<Impl>()) {
  if (!(options_.near_m > 0 && options_.far_m > options_.near_m && std::isfinite(options_.far_m)))
    throw InputError("renderer: need 0 < near_m < far_m (near " + std::to_string(options_.near_m) +
                     ", far " + std::to_string(options_.far_m) + ")");
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->ctx)
    throw RuntimeFailure("renderer: OSMesaCreateContextAttribs (GL 3.3 core) failed");
  impl_->MakeCurrent();
  if (!glGetString(GL_VERSION))
    throw RuntimeFailure("renderer: glGetString returned NULL (is libGL linked with OSMesa?)");
  GLuint vs = Compile(GL_VERTEX_SHADER, kVertexShader);
  GLuint fs = Compile(GL_FRAGMENT_SHADER, kFragmentShader);
  GLuint prog = glCreateProgram();
  glAttachShader(prog, vs);
  glAttachShader(prog, fs);
  glLinkProgram(prog);
  GLint ok = 0;
  glGetProgramiv(prog, GL_LINK_STATUS, &ok);
  glDeleteShader(vs);
  glDeleteShader(fs);
  if (!ok) throw RuntimeFailure("renderer: shader program link failed");
  impl_->program = prog;
  impl_->loc_X_CM = glGetUniformLocation(prog, "X_CM");
  impl_->loc_P = glGetUniformLocation(prog, "P");
  impl_->loc_albedo = glGetUniformLocation(prog, "albedo");
  impl_->loc_ambient = glGetUniformLocation(prog, "ambient");
}

Renderer::~Renderer() {
  if (!impl_ || !impl_->ctx) return;
  impl_->MakeCurrent();
  for (auto& [mesh, b] : impl_->cache) Impl::Release(b);
  if (impl_->fbo) {
    glDeleteFramebuffers(1, &impl_->fbo);
    glDeleteRenderbuffers(1, &impl_->colour_rb);
    glDeleteRenderbuffers(1, &impl_->depth_rb);
  }
  if (impl_->program) glDeleteProgram(impl_->program);
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(impl_->ctx);
}

void Renderer::Forget(const geometry::TriangleMesh* mesh) {
  auto it = impl_->cache.find(mesh);
  if (it == impl_->cache.end()) return;
  impl_->MakeCurrent();
  Impl::Release(it->second);
  impl_->cache.erase(it);
}

int Renderer::cached_meshes() const { return static_cast<int>(impl_->cache.size()); }

std::string Renderer::gl_info() const {
  impl_->MakeCurrent();
  const auto* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const auto* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + " / " + (v ? v : "?");
}

RenderedView Renderer::Render(const std::vector<PosedMesh>& meshes, const Pose& X_WC,
                              const CameraIntrinsics& K, bool with_colour) {
  RenderedView out;
  RenderInto(meshes, X_WC, K, with_colour, &out);
  return out;
}

void Renderer::RenderInto(const std::vector<PosedMesh>& meshes, const Pose& X_WC,
                          const CameraIntrinsics& K, bool with_colour, RenderedView* out_view) {
  KITTWIN_DEMAND(out_view != nullptr);
  CheckView(X_WC, K);
  Impl& I = *impl_;
  I.MakeCurrent();
  I.EnsureFbo(K.width, K.height);
  glBindFramebuffer(GL_FRAMEBUFFER, I.fbo);
  glViewport(0, 0, K.width, K.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  // Row 0 of the image is rendered into GL row 0 (a mirror), so outward CCW faces appear CW.
  glFrontFace(GL_CW);
  const auto& bg = options_.background_rgb;
  glClearColor(bg.x(), bg.y(), bg.z(), 1.0f);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glUseProgram(I.program);
  const Eigen::Matrix4f P =
      ProjectionFromIntrinsics(K, options_.near_m, options_.far_m).cast<float>();
  glUniformMatrix4fv(I.loc_P, 1, GL_FALSE, P.data());
  glUniform1f(I.loc_ambient, options_.ambient);
  const Pose X_CW = X_WC.inverse();
  for (size_t i = 0; i < meshes.size(); ++i) {
    const PosedMesh& pm = meshes[i];
    if (!pm.mesh) throw InputError("renderer: mesh " + std::to_string(i) + " is null");
    if (!Finite(pm.X_WM))
      throw InputError("renderer: pose of mesh " + std::to_string(i) + " is not finite");
    if (pm.mesh->empty()) continue;
    const MeshBuffers& b = I.Buffers(pm.mesh);
    const Eigen::Matrix4f X_CM = (X_CW * pm.X_WM).matrix().cast<float>();
    glUniformMatrix4fv(I.loc_X_CM, 1, GL_FALSE, X_CM.data());
    glUniform3f(I.loc_albedo, pm.rgb.x(), pm.rgb.y(), pm.rgb.z());
    glBindVertexArray(b.vao);
    glDrawElements(GL_TRIANGLES, b.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);

  RenderedView& out = *out_view;
  out.K = K;
  out.X_WC = X_WC;
  const size_t n = static_cast<size_t>(K.width) * K.height;
  out.depth_m.resize(n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, K.width, K.height, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth_m.data());
  I.rgba.resize(4 * n);
  glReadPixels(0, 0, K.width, K.height, GL_RGBA, GL_UNSIGNED_BYTE, I.rgba.data());
  if (glGetError() != GL_NO_ERROR) throw RuntimeFailure("renderer: GL error during rendering");

  // Metric depth from the window depth d in double: z = 2fn / ((f+n) - (2d-1)(f-n)).
  const double nr = options_.near_m, fr = options_.far_m;
  int back = 0, at_near = 0;
  for (size_t i = 0; i < n; ++i) {
    const double d = out.depth_m[i];
    if (d >= 1.0) {
      out.depth_m[i] = 0.0f;
      continue;
    }
    if (I.rgba[4 * i + 3] < 128) ++back;
    if (d <= 0.0) ++at_near;
    out.depth_m[i] = static_cast<float>(2.0 * fr * nr / ((fr + nr) - (2.0 * d - 1.0) * (fr - nr)));
  }
  out.backface_pixels = back;
  if (options_.max_backface_fraction < 1.0 &&
      back + at_near > options_.max_backface_fraction * static_cast<double>(n)) {
    const Eigen::Vector3d p = X_WC.translation();
    std::ostringstream msg;
    msg << "renderer: the camera at (" << p.x() << ", " << p.y() << ", " << p.z()
        << ") m is inside a mesh or closer than the near plane (" << options_.near_m
        << " m): " << (100.0 * (back + at_near) / n) << "% of the image shows inner faces";
    throw InputError(msg.str());
  }
  if (!with_colour) out.rgb.clear();
  if (with_colour) {
    out.rgb.resize(3 * n);
    for (size_t i = 0; i < n; ++i) {
      out.rgb[3 * i + 0] = I.rgba[4 * i + 0];
      out.rgb[3 * i + 1] = I.rgba[4 * i + 1];
      out.rgb[3 * i + 2] = I.rgba[4 * i + 2];
    }
  }
}

}  // namespace kittwin::render
