// An OpenGL context for MuJoCo's renderer without a display (video of a run, replay to a file):
// EGL on Mesa's surfaceless platform (EGL_PLATFORM_SURFACELESS_MESA), no window and no X
// server; MuJoCo draws into its offscreen framebuffer (mjr_setBuffer(mjFB_OFFSCREEN)) and
// mjr_readPixels reads it back. The desktop OpenGL API is bound (MuJoCo 2.2's renderer needs
// the compatibility profile, which Mesa's llvmpipe provides).
// Construction makes the context current on the calling thread; it throws std::runtime_error
// naming the EGL call that failed (no EGL, no surfaceless platform, no OpenGL config).
#pragma once

namespace aimpc::viz {

class HeadlessGlContext {
 public:
  HeadlessGlContext();
  ~HeadlessGlContext();
  HeadlessGlContext(const HeadlessGlContext&) = delete;
  HeadlessGlContext& operator=(const HeadlessGlContext&) = delete;
  // Makes the context current on the calling thread (again).
  void makeCurrent();

 private:
  void* display_ = nullptr;
  void* context_ = nullptr;
};

}  // namespace aimpc::viz
