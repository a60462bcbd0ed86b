// The parameter panel's pixels, kept between frames: Dear ImGui's draw lists are hashed each
// frame and drawn (text, blended quads: a few ms of llvmpipe's time per frame) only when they
// change; otherwise last frame's panel is copied into the window.
#pragma once
#include <cstdint>

struct ImDrawData;

namespace shadelab::viewer {

class PanelCache {
public:
  PanelCache() = default;
  PanelCache(const PanelCache&) = delete;
  PanelCache& operator=(const PanelCache&) = delete;
  ~PanelCache();
  // Puts the panel's rectangle (x, y from the bottom left, w, h framebuffer pixels) of `data`
  // in the window (framebuffer fw x fh): drawn into the cache first if it differs from the last.
  void show(ImDrawData* data, int fw, int fh, int x, int y, int w, int h);
  // How many times the panel was drawn by ImGui (into the cache, or straight into a multisampled
  // window): what tests/viewer/test_panel_cache.cpp counts.
  int draws() const { return draws_; }

private:
  unsigned fbo_ = 0, color_ = 0;
  int fw_ = 0, fh_ = 0, window_samples_ = -1;  // -1: not asked yet
  std::uint64_t hash_ = 0;
  int draws_ = 0;
};

}  // namespace shadelab::viewer
