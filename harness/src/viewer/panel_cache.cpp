#include "viewer/panel_cache.hpp"

#include <epoxy/gl.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <string_view>

#include "shadelab/util.hpp"

namespace shadelab::viewer {
namespace {

// FNV-1a (shadelab/util.hpp) over bytes: the draw lists are a few thousand vertices, hashed in
// microseconds.
void mix(std::uint64_t& h, const void* data, std::size_t bytes) {
  h = fnv1a(std::string_view(static_cast<const char*>(data), bytes), h);
}

// Everything the ImGui backend's drawing depends on: vertices, indices, commands (clip
// rectangle, texture, ranges) and the display's position and size.
std::uint64_t hash_of(const ImDrawData* d, int fw, int fh) {
  std::uint64_t h = kFnv1aBasis;
  mix(h, &fw, sizeof fw), mix(h, &fh, sizeof fh);
  mix(h, &d->DisplayPos, sizeof d->DisplayPos), mix(h, &d->DisplaySize, sizeof d->DisplaySize);
  mix(h, &d->FramebufferScale, sizeof d->FramebufferScale);
  for (int n = 0; n < d->CmdListsCount; ++n) {
    const ImDrawList* list = d->CmdLists[n];
    mix(h, list->VtxBuffer.Data, std::size_t(list->VtxBuffer.Size) * sizeof(ImDrawVert));
    mix(h, list->IdxBuffer.Data, std::size_t(list->IdxBuffer.Size) * sizeof(ImDrawIdx));
    for (const ImDrawCmd& c : list->CmdBuffer) {
      mix(h, &c.ClipRect, sizeof c.ClipRect), mix(h, &c.TextureId, sizeof c.TextureId);
      mix(h, &c.VtxOffset, sizeof c.VtxOffset), mix(h, &c.IdxOffset, sizeof c.IdxOffset);
      mix(h, &c.ElemCount, sizeof c.ElemCount);
      const bool callback = c.UserCallback != nullptr;
      mix(h, &callback, sizeof callback);
    }
  }
  return h;
}

}  // namespace

PanelCache::~PanelCache() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (color_) glDeleteTextures(1, &color_);
}

void PanelCache::show(ImDrawData* data, int fw, int fh, int x, int y, int w, int h) {
  if (w <= 0 || h <= 0) return;
  if (window_samples_ < 0) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetIntegerv(GL_SAMPLES, &window_samples_);
  }
  if (window_samples_ > 0) {
    // A multisampled window (a driver forcing MSAA) takes no blit from a plain texture: draw as is.
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fw, fh);
    ImGui_ImplOpenGL3_RenderDrawData(data);
    ++draws_;
    return;
  }
  std::uint64_t hash = hash_of(data, fw, fh);
  if (!fbo_ || fw != fw_ || fh != fh_) {
    // The whole window's size: the ImGui backend sets its viewport and projection from it.
    if (!fbo_) glGenFramebuffers(1, &fbo_), glGenTextures(1, &color_);
    glBindTexture(GL_TEXTURE_2D, color_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, fw, fh, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_, 0);
    fw_ = fw, fh_ = fh, hash_ = hash + 1;  // nothing drawn yet
  }
  if (hash != hash_) {
    // The window's clear colour under the panel, as when ImGui drew into the window itself.
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, fw, fh);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(0.12f, 0.12f, 0.13f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(data);
    ++draws_;
    hash_ = hash;
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
  glBlitFramebuffer(x, y, x + w, y + h, x, y, x + w, y + h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace shadelab::viewer
