// Off-screen OSMesa (llvmpipe) rendering of posed triangle meshes: exact linear metric depth
// (metres, float, 0 = no surface) and Lambert-shaded colour from a pinhole camera X_WC (OpenCV
// frame: x right, y down, z forward) with intrinsics K. No X display, no Bullet. Throws
// InputError for bad input (zero-size image, non-finite pose/intrinsics, camera inside a mesh)
// and RuntimeFailure when no OSMesa context can be made.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "common/depth_frame.h"
#include "common/pose.h"
#include "geometry/mesh.h"

namespace kittwin::render {

/// A mesh placed in the world. The mesh is referenced, not copied: it must outlive the
/// Renderer's use of it. Its vertex buffers are cached by address (meshes are static; only
/// poses change); call Renderer::Forget before changing or freeing a mesh that was rendered.
struct PosedMesh {
  const geometry::TriangleMesh* mesh = nullptr;
  Pose X_WM = Pose::Identity();
  Eigen::Vector3f rgb{0.7f, 0.7f, 0.7f};  // albedo in [0, 1]
};

struct RenderOptions {
  /// Clip planes (m). With a 32F depth buffer and the depth reconstructed in double, the
  /// error stays below ~5 um over 0.3-2 m for these defaults.
  double near_m = 0.05;
  double far_m = 20.0;
  /// Camera-inside-a-mesh check: if more than this fraction of the image shows the inside
  /// (back faces) of meshes, Render throws InputError. 1 disables the check.
  double max_backface_fraction = 0.2;
  Eigen::Vector3f background_rgb{0.05f, 0.05f, 0.05f};
  float ambient = 0.25f;  // Lambert: colour = rgb * (ambient + (1 - ambient) |cos|)
};

/// One rendered view. depth_m is the z coordinate in the camera frame (not the ray length),
/// row-major, row 0 at the top of the image, 0 where no surface was hit.
struct RenderedView {
  CameraIntrinsics K;
  Pose X_WC = Pose::Identity();
  std::vector<float> depth_m;  // width*height
  std::vector<uint8_t> rgb;    // width*height*3, empty if colour was not asked for
  int backface_pixels = 0;     // pixels showing a back face (inside of a mesh)
  float depth(int u, int v) const { return depth_m[static_cast<size_t>(v) * K.width + u]; }
};

/// Checks intrinsics and pose; throws InputError with a message naming the bad value.
void CheckView(const Pose& X_WC, const CameraIntrinsics& K);

/// The OpenGL clip-from-camera matrix for the OpenCV camera frame and pixel convention (pixel
/// (u, v) centre at u, v; row 0 at the top rendered into GL row 0), principal point included.
Eigen::Matrix4d ProjectionFromIntrinsics(const CameraIntrinsics& K, double near_m, double far_m);

/// Owns one OSMesa context (created once, ~20 ms) and an FBO with a DEPTH32F attachment that is
/// resized when the image size changes. Not thread-safe: use one Renderer per thread.
class Renderer {
 public:
  explicit Renderer(RenderOptions options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Renders `meshes` seen from X_WC. with_colour = false skips the colour read-back.
  RenderedView Render(const std::vector<PosedMesh>& meshes, const Pose& X_WC,
                      const CameraIntrinsics& K, bool with_colour = true);
  /// The same into `out`, reusing its buffers (no page faults for fresh image buffers: large
  /// allocations are mmap'd when M_TRIM_THRESHOLD is set without M_MMAP_THRESHOLD).
  void RenderInto(const std::vector<PosedMesh>& meshes, const Pose& X_WC, const CameraIntrinsics& K,
                  bool with_colour, RenderedView* out);

  /// Drops the cached GPU buffers of `mesh` (call before modifying or freeing it).
  void Forget(const geometry::TriangleMesh* mesh);
  /// Number of meshes with cached buffers.
  int cached_meshes() const;

  const RenderOptions& options() const { return options_; }
  /// GL_RENDERER / GL_VERSION strings of the context (e.g. "llvmpipe ...", "4.5 (Core ...)").
  std::string gl_info() const;

 private:
  struct Impl;
  RenderOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kittwin::render
