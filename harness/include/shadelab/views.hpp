// Views as renders: a lab's [views.*], its seeded [random_views] and a check's parameter sets
// become cameras, lights and uniform values (ViewInstance); a view and the files of one
// submission become a RenderJob. grade, render, the study module and the viewer share this.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shadelab/lab.hpp"
#include "shadelab/render.hpp"

namespace shadelab {

// A view as rendered: a camera, a light and the uniform values set on top of the lab's [uniforms].
struct ViewInstance {
  std::string name;
  int line = 0;  // lab.toml line of the view's table (or of [random_views])
  Camera camera;
  glm::vec3 light{1, 1.5f, 2};
  nlohmann::json uniforms = nlohmann::json::object();
};

// The lab's view `name` with `params` set over its own params. Throws InputError naming the
// lab's views when there is no such view.
ViewInstance view_instance(const Lab& lab, const std::string& name,
                           const nlohmann::json& params = nlohmann::json::object());

// Every view a check renders, in order: its named views, then `random_views` seeded views
// ("random1", ...: the same for the same seed, lab and check on every platform), each once
// per parameter set (named "view@k=v,..." when the check has several). A stress check's are
// stress_check_views.
std::vector<ViewInstance> expand_views(const Lab& lab, const CheckSpec& check, std::uint64_t seed);

// The view of one value of a [[stress]] input: the stress's view and params, the input's params,
// then the input's uniform set to `value` or the camera tilted to it (polar_deg); a define input
// leaves the view as it is (the caller sets the define).
ViewInstance stress_view(const Lab& lab, const StressSpec& stress, const StressInput& input, double value);
// A stress check's views: one per value of each input of its [[stress]], named "LABEL = VALUE".
std::vector<ViewInstance> stress_check_views(const Lab& lab, const CheckSpec& check);

// The view moved to `polar_deg` degrees from `axis` around its target, keeping its azimuth and
// distance (a sweep over the view angle); its up vector is replaced when it would be parallel.
ViewInstance tilted(ViewInstance view, const glm::vec3& axis, float polar_deg);

// The render job for `program` at `view`: exercise `exercise_from_submission` ("all", one
// exercise name, or "" for none) from `submission_dir`, every other exercise from
// `reference_dir`, `variants` (lab [[variants]] names) replacing their exercise's file. The
// job's uniforms are final: the lab's [uniforms] with the view's values over them.
RenderJob make_render_job(const Lab& lab, const std::filesystem::path& reference_dir,
                          const std::filesystem::path& submission_dir, const std::string& program,
                          const nlohmann::json& defines, const ViewInstance& view,
                          const std::string& exercise_from_submission, const std::vector<std::string>& variants,
                          std::array<int, 2> resolution);

}  // namespace shadelab
