#include "grade/prefetch.hpp"

#include "shadelab/study.hpp"

namespace shadelab::grading {

namespace {
std::string key_of(const RenderJob& job) { return job.to_json().dump(); }
}  // namespace

SubmissionPrefetch::SubmissionPrefetch(std::vector<std::vector<RenderJob>> checks, RenderWorker& front,
                                       RenderWorker& back, std::function<bool()> out_of_time)
    : checks_(std::move(checks)), out_of_time_(std::move(out_of_time)) {
  keys_.resize(checks_.size());
  for (std::size_t c = 0; c < checks_.size(); ++c) {
    std::vector<RenderJob> unique;
    for (RenderJob& job : checks_[c]) {
      std::string key = key_of(job);
      // The same render asked twice (by two checks) is made once; the second asker finds it in
      // the render cache, or makes it again without one.
      if (!entries_.try_emplace(key).second) continue;
      keys_[c].push_back(std::move(key));
      unique.push_back(std::move(job));
    }
    checks_[c] = std::move(unique);
    if (!checks_[c].empty()) pending_.push_back(c);
  }
  front_ = std::thread([this, &front] { work(front, false); });
  back_ = std::thread([this, &back] { work(back, true); });
}

SubmissionPrefetch::~SubmissionPrefetch() {
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;  // the renders under way finish; nothing new starts
  }
  front_.join();
  back_.join();
}

void SubmissionPrefetch::drop_rest(std::size_t check, std::size_t from) {
  for (std::size_t i = from; i < keys_[check].size(); ++i) entries_[keys_[check][i]].state = State::dropped;
}

void SubmissionPrefetch::work(RenderWorker& worker, bool from_back) {
  std::unique_lock lock(mutex_);
  while (!pending_.empty()) {
    std::size_t check = 0;
    if (from_back) {
      check = pending_.back();
      pending_.pop_back();
    } else {
      check = pending_.front();
      pending_.pop_front();
    }
    for (std::size_t i = 0; i < checks_[check].size(); ++i) {
      if (!stopped_ && out_of_time_ && out_of_time_()) stopped_ = true;
      if (stopped_) {
        drop_rest(check, i);
        break;
      }
      lock.unlock();
      SharedRenderStats stats;
      RenderResult r;
      try {
        r = timed_render(worker, checks_[check][i], stats);
      } catch (const std::exception& e) {  // the checks render it themselves and say what failed
        r.outcome = RenderOutcome::internal_error;
        r.message = e.what();
      }
      lock.lock();
      if (r.outcome == RenderOutcome::internal_error) {
        stopped_ = true;
        drop_rest(check, i);
        break;
      }
      const RenderOutcome outcome = r.outcome;
      Entry& e = entries_[keys_[check][i]];
      e.render = {std::move(r), stats.snapshot()};
      e.state = State::done;
      changed_.notify_all();
      if (outcome == RenderOutcome::compile_error || outcome == RenderOutcome::input_error) {
        drop_rest(check, i + 1);  // the check stops at its first view's error
        break;
      }
      if (outcome != RenderOutcome::ok) {
        stopped_ = true;  // a timeout or a crash: the checks after it decide what still renders
        drop_rest(check, i + 1);
        break;
      }
    }
    if (stopped_) break;
  }
  if (stopped_) {
    for (std::size_t check : pending_) drop_rest(check, 0);
    pending_.clear();
  }
  changed_.notify_all();
}

std::optional<SubmissionPrefetch::Render> SubmissionPrefetch::take(const RenderJob& job) {
  std::unique_lock lock(mutex_);
  auto it = entries_.find(key_of(job));
  if (it == entries_.end()) return std::nullopt;
  changed_.wait(lock, [&] { return it->second.state != State::queued; });
  std::optional<Render> out;
  if (it->second.state == State::done) out = std::move(it->second.render);
  entries_.erase(it);
  return out;
}

}  // namespace shadelab::grading
