// Reference renders behind the disk cache, the render counters the grade reports, and the
// StudySession the study verbs run on.
#include <fmt/format.h>

#include <chrono>

#include "shadelab/assets.hpp"
#include "shadelab/error.hpp"
#include "shadelab/study.hpp"
#include "shadelab/util.hpp"
#include "study/render_cache.hpp"

namespace shadelab {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void SharedRenderStats::add_render(const RenderResult& r, double wall_ms) {
  RenderStats d;
  d.renders = 1;
  d.render_wall_ms = wall_ms;
  auto num = [&](const char* key) { return r.stats.contains(key) ? r.stats[key].get<double>() : 0.0; };
  d.compile_ms = num("compile_ms");
  d.draw_ms = num("draw_ms");
  d.textures_ms = num("textures_ms");
  d.textures_generated = int(num("textures_generated"));
  add(d);
}

void SharedRenderStats::add(const RenderStats& delta) {
  std::lock_guard lock(mutex_);
  stats_ += delta;
}

RenderStats SharedRenderStats::snapshot() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

RenderResult timed_render(RenderWorker& worker, const RenderJob& job, SharedRenderStats& stats) {
  auto t0 = Clock::now();
  RenderResult r = worker.render(job);
  stats.add_render(r, std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  return r;
}

void throw_reference_failure(const RenderResult& r, const std::string& what) {
  if (r.outcome == RenderOutcome::compile_error) {
    if (!r.diagnostics.empty()) {
      const Diagnostic& d = r.diagnostics.front();
      std::string text = fmt::format("{}: {} (the reference does not compile, {}; fix this file)",
                                     d.severity.empty() ? "error" : d.severity, d.message, what);
      if (!d.source_line.empty()) text += "\n    " + d.source_line;
      throw InputError(text, d.file, d.line);
    }
    throw InputError(fmt::format("the reference does not compile, {}: {}", what, r.message));
  }
  if (r.outcome == RenderOutcome::input_error)  // the message is located already
    throw InputError(fmt::format("{} (the reference, {})", r.message, what));
  throw InternalError(fmt::format("the reference fails, {}: {}", what, r.message));
}

struct ReferenceRenders::Cache {
  RenderCache cache;
  std::string fingerprint;
};

ReferenceRenders::ReferenceRenders(const Lab& lab, fs::path reference_dir, const fs::path& cache_dir,
                                   RenderWorker& worker, SharedRenderStats& stats)
    : lab_(lab),
      reference_dir_(std::move(reference_dir)),
      cache_(std::make_unique<Cache>(Cache{RenderCache(cache_dir / "renders"), {}})),
      worker_(worker),
      stats_(stats) {
  cache_->fingerprint = cache_->cache.fingerprint({lab.dir, reference_dir_});
  // Generated textures belong to the render's inputs too: their request hashes carry each
  // generator's version, so a changed generator never serves a stale reference image.
  for (auto& [name, spec] : lab.textures)
    if (!spec.request.generator.empty()) cache_->fingerprint += name + "=" + texture_request_hash(spec.request) + ";";
  // So do generated meshes: lab.toml names the generator and its parameters, the version its code.
  for (auto& [name, spec] : lab.meshes)
    if (!spec.generator.empty()) {
      auto it = mesh_generators().find(spec.generator);
      cache_->fingerprint += "mesh:" + name + "=" + spec.generator + "@" +
                             std::to_string(it == mesh_generators().end() ? 0 : it->second.version) + ";";
    }
  // And the driver: a reference rendered on one GL backend or renderer is not another's.
  nlohmann::json gl = worker_.gl_info_for_keys();
  cache_->fingerprint += "gl=" + gl.value("backend", std::string("osmesa")) + "/" + gl.value("gl_renderer", "") + ";";
}

ReferenceRenders::~ReferenceRenders() = default;

const std::string& ReferenceRenders::fingerprint() const { return cache_->fingerprint; }

RenderJob ReferenceRenders::job(const std::string& program, const nlohmann::json& defines, const ViewInstance& view,
                                const std::vector<std::string>& variants, std::array<int, 2> resolution) const {
  return make_render_job(lab_, reference_dir_, reference_dir_, program, defines, view, "", variants, resolution);
}

RenderResult ReferenceRenders::render(const RenderJob& job) {
  std::string key = cache_->cache.key(cache_->fingerprint, job.to_json().dump());
  RenderResult r;
  if (cache_->cache.load(key, r.image)) {
    r.outcome = RenderOutcome::ok;
    RenderStats hit;
    hit.reference_cache_hits = 1;
    stats_.add(hit);
    return r;
  }
  r = timed_render(worker_, job, stats_);
  // A worker that died under the reference (OOM killer, a stray kill, a driver fault) says
  // nothing about the shaders: retry on a fresh worker; only a second death is an error.
  if (r.outcome == RenderOutcome::crash) {
    RenderStats retry;
    retry.reference_retries = 1;
    stats_.add(retry);
    r = timed_render(worker_, job, stats_);
  }
  if (r.outcome == RenderOutcome::ok) cache_->cache.store(key, r.image);
  return r;
}

RenderResult ReferenceRenders::render_or_throw(const RenderJob& job, const std::string& what) {
  RenderResult r = render(job);
  if (r.outcome != RenderOutcome::ok) throw_reference_failure(r, what);
  return r;
}

namespace {
WorkerOptions study_worker_options(const StudySessionOptions& o, const std::filesystem::path& cache_dir,
                                   const char* role, double timeout_s) {
  WorkerOptions wo;
  wo.root = o.root;
  wo.cache_dir = cache_dir;
  wo.display_base = std::filesystem::current_path();
  wo.backend = o.backend;
  wo.optimise_shader_code = o.optimise_shader_code;
  wo.timeout_s = timeout_s;
  wo.role = role;
  return wo;
}
}  // namespace

StudySession::StudySession(const StudySessionOptions& o)
    : cache_dir(cache_folder(o.root, o.cache_dir)),
      lab(load_lab(o.root / "labs" / o.lab)),
      reference_worker(study_worker_options(o, cache_dir, "reference", o.reference_timeout_s)),
      submission_worker(study_worker_options(o, cache_dir, "submission", o.submission_timeout_s)),
      reference(lab, o.root / "reference" / lab.name, cache_dir, reference_worker, stats) {}

}  // namespace shadelab
