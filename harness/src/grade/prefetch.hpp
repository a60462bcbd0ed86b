// A lab's submission renders made ahead of its checks by two render workers at once, so a grade
// uses both cores: llvmpipe compiles a program and draws on the calling thread of its process,
// and one worker left the second core idle through every shader compile (the one-exercise
// re-grade was 1.0 s wall for 1.0 s of CPU). The checks are still judged one after the other in
// lab order; they take their renders from here (CheckRun::cached_render), so the verdicts do not
// depend on which worker made an image.
#pragma once
#include <condition_variable>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "shadelab/render.hpp"
#include "shadelab/results.hpp"

namespace shadelab::grading {

class SubmissionPrefetch {
public:
  // `checks`: per check, in lab order, the renders it will ask for, in view order. The first
  // worker takes checks from the front (the order they are judged in, so judging follows it
  // closely), the second from the back; a check stays on one worker, which compiles its program
  // once. A check stops at its first compile error (every view has it); a timeout or a crash
  // stops the whole prefetch (what is left renders as it would without one: a hung program must
  // cost one timeout, not one per worker).
  // `out_of_time` (the submission's budget) is asked before each render.
  SubmissionPrefetch(std::vector<std::vector<RenderJob>> checks, RenderWorker& front, RenderWorker& back,
                     std::function<bool()> out_of_time);
  ~SubmissionPrefetch();
  SubmissionPrefetch(const SubmissionPrefetch&) = delete;
  SubmissionPrefetch& operator=(const SubmissionPrefetch&) = delete;

  struct Render {
    RenderResult result;
    RenderStats stats;  // what it cost, counted by the check that takes it
  };
  // The render of `job`, waiting for it if it is under way; nullopt when it was not given to the
  // prefetch, was taken already, or was dropped (the prefetch stopped before it).
  std::optional<Render> take(const RenderJob& job);

private:
  enum class State { queued, done, dropped };
  struct Entry {
    State state = State::queued;
    Render render;
  };
  void work(RenderWorker& worker, bool from_back);
  void drop_rest(std::size_t check, std::size_t from);  // with mutex_ held

  std::vector<std::vector<RenderJob>> checks_;
  std::vector<std::vector<std::string>> keys_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::size_t> pending_;  // checks no worker has started
  std::map<std::string, Entry> entries_;
  bool stopped_ = false;
  std::function<bool()> out_of_time_;
  std::thread front_, back_;
};

}  // namespace shadelab::grading
