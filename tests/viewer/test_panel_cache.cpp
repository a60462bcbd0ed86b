// The viewer's PanelCache (harness/src/viewer/panel_cache.*), in a GLFW window under the Xvfb
// that viewer_cases.sh starts (Dear ImGui's GL3 backend loads GL through GLX, so no OSMesa here):
// the panel it puts in the window is the pixels ImGui draws straight into the window, over
// exactly the panel's rectangle; an unchanged panel is not drawn again, a changed one is.
#include <epoxy/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_opengl3.h>

#include <cstdio>
#include <string>
#include <vector>

#include "viewer/panel_cache.hpp"
#include "viewer/platform_glfw.hpp"

namespace {

int failures = 0;
void expect(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) ++failures;
}

struct Rect {
  int x, y, w, h;  // framebuffer pixels from the bottom left
};

// The window's RGB over `r` (alpha left out: the cache's texture keeps its own).
std::vector<unsigned char> read_rgb(const Rect& r) {
  std::vector<unsigned char> px(std::size_t(r.w) * r.h * 3);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(r.x, r.y, r.w, r.h, GL_RGB, GL_UNSIGNED_BYTE, px.data());
  return px;
}

void clear_window(float r, float g, float b) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(r, g, b, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

// One frame of a panel like the viewer's: a window on the right half with a few lines and a slider.
ImDrawData* panel_frame(const std::string& line, float slider, int fw, int fh) {
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(float(fw), float(fh));
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(float(fw / 2), 0));
  ImGui::SetNextWindowSize(ImVec2(float(fw - fw / 2), float(fh)));
  ImGui::Begin("parallax", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::TextUnformatted("showing: submission");
  ImGui::TextUnformatted(line.c_str());
  ImGui::Separator();
  ImGui::SliderFloat("height_scale", &slider, 0.0f, 0.1f, "%.4f");
  ImGui::End();
  ImGui::Render();
  return ImGui::GetDrawData();
}

// What the viewer drew before the cache: ImGui straight into the window, over its clear colour.
std::vector<unsigned char> drawn_directly(ImDrawData* data, int fw, int fh, const Rect& panel) {
  clear_window(0.12f, 0.12f, 0.13f);
  glViewport(0, 0, fw, fh);
  ImGui_ImplOpenGL3_RenderDrawData(data);
  return read_rgb(panel);
}

}  // namespace

int main() {
  try {
    shadelab::GlfwPlatform platform(480, 320, "test_panel_cache");
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(platform.window(), &fw, &fh);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplOpenGL3_Init("#version 330");
    const Rect panel{fw / 2, 0, fw - fw / 2, fh};
    const Rect left_of_panel{fw / 2 - 8, fh / 2, 8, 8};
    for (int i = 0; i < 2; ++i) panel_frame("frame 0", 0.05f, fw, fh);  // a new ImGui window settles

    shadelab::viewer::PanelCache cache;
    auto shown = [&](ImDrawData* data) {  // the window after the cache put the panel in it
      clear_window(1.0f, 0.0f, 1.0f);      // magenta: what the cache must not touch shows
      cache.show(data, fw, fh, panel.x, panel.y, panel.w, panel.h);
      return read_rgb(panel);
    };

    ImDrawData* first = panel_frame("frame time 12.5 ms", 0.05f, fw, fh);
    const auto direct_first = drawn_directly(first, fw, fh, panel);
    expect(shown(first) == direct_first, "the cached panel is the panel ImGui draws into the window");
    expect(cache.draws() == 1, "the first frame is drawn (draws " + std::to_string(cache.draws()) + ")");
    const auto outside = read_rgb(left_of_panel);
    bool magenta = true;
    for (std::size_t i = 0; i < outside.size(); i += 3)
      magenta = magenta && outside[i] == 255 && outside[i + 1] == 0 && outside[i + 2] == 255;
    expect(magenta, "the window left of the panel is untouched");

    for (int i = 0; i < 3; ++i) {
      ImDrawData* same = panel_frame("frame time 12.5 ms", 0.05f, fw, fh);
      expect(shown(same) == direct_first, "an unchanged panel shows the same pixels");
    }
    expect(cache.draws() == 1, "an unchanged panel is not drawn again (draws " + std::to_string(cache.draws()) + ")");

    ImDrawData* text = panel_frame("frame time 13.0 ms", 0.05f, fw, fh);
    const auto direct_text = drawn_directly(text, fw, fh, panel);
    expect(direct_text != direct_first, "the new text changes the panel's pixels");
    expect(shown(text) == direct_text, "a changed line is drawn again, as ImGui draws it");
    expect(cache.draws() == 2, "a changed line is drawn (draws " + std::to_string(cache.draws()) + ")");

    ImDrawData* slider = panel_frame("frame time 13.0 ms", 0.08f, fw, fh);
    const auto direct_slider = drawn_directly(slider, fw, fh, panel);
    expect(shown(slider) == direct_slider && direct_slider != direct_text, "a moved slider is drawn again");
    expect(cache.draws() == 3, "a moved slider is drawn (draws " + std::to_string(cache.draws()) + ")");

    ImGui_ImplOpenGL3_Shutdown();
    ImGui::DestroyContext();
  } catch (const std::exception& e) {
    std::printf("FAIL: %s\n", e.what());
    return 1;
  }
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? 0 : 1;
}
