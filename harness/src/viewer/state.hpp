// What the viewer shows, as data: camera orbit, defines, uniforms, variants, time, which side
// (submission or reference). Keys change it; it turns into the RenderJob the renderer draws,
// the same job `shadelab render` would build for the same view, defines and uniforms.
#pragma once
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shadelab/lab.hpp"
#include "shadelab/render.hpp"
#include "viewer/config.hpp"

namespace shadelab::viewer {

// Where each exercise comes from in the viewer: the submission's file when it has one that
// differs from the lab's template, else the reference's (not written yet), as the window says.
struct ExerciseSource {
  std::string file;
  bool from_submission = false;
  std::string why;   // "yours", "reference: not in your folder", "reference: the template, not written yet" (in the lab's language)
};

class ViewerState {
public:
  ViewerState(const Lab& lab, ViewerConfig config);

  // A key of the lab's [[viewer.keys]] (true when it is one).
  bool press(int key_code);
  // Mouse orbit in degrees (azimuth around the view's up axis, elevation) and zoom (factor).
  void orbit(double azimuth_deg, double elevation_deg);
  void zoom(double factor);
  void reset_camera();
  // Advances the time uniform while playing.
  void advance(double seconds);

  Camera camera() const;
  // The uniforms in effect over the lab's [uniforms] (what `render --set` would pass).
  nlohmann::json uniforms() const { return uniforms_; }
  nlohmann::json defines() const { return defines_; }
  const std::vector<std::string>& variants() const { return variants_; }
  // The render job of one side.
  RenderJob job(const std::filesystem::path& reference_dir, const std::vector<ExerciseSource>& sources,
                bool reference_side, const std::filesystem::path& submission_dir) const;

  const ViewerConfig& config() const { return config_; }
  double uniform_number(const std::string& name) const;
  void set_uniform(const std::string& name, double value);
  bool playing = false;
  bool show_reference = false;
  bool show_difference = false;
  // A one-line summary for the window: defines, the uniforms keys change, time.
  std::string summary() const;

private:
  const Lab* lab_;
  ViewerConfig config_;
  Camera base_;
  glm::vec3 light_;
  double azimuth_deg_ = 0, elevation_deg_ = 0, zoom_ = 1;
  nlohmann::json defines_, uniforms_;
  std::vector<std::string> variants_;
  // A toggle key's state: what it replaced, to put back on the next press.
  std::map<int, nlohmann::json> toggled_;
};

// The source of each exercise file (see ExerciseSource); `template_dir` is root/student/<lab>.
std::vector<ExerciseSource> exercise_sources(const Lab& lab, const std::filesystem::path& submission_dir,
                                             const std::filesystem::path& template_dir, bool reference_only);

}  // namespace shadelab::viewer
