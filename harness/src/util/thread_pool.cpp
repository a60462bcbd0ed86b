// The pool behind parallel_for: one queue of calls; each worker takes the next unclaimed index of
// the oldest call. Tasks are coarse (a band of rows), so one mutex is enough.
#include "shadelab/thread_pool.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <future>
#include <mutex>
#include <thread>
#include <vector>

namespace shadelab {
namespace {

struct Call {
  const std::function<void(int)>* task = nullptr;
  int count = 0;
  int claimed = 0;  // indices handed out
  int finished = 0;
  std::exception_ptr error;
  std::condition_variable all_finished;
};

class Pool {
public:
  Pool() : threads_(std::max(1u, std::thread::hardware_concurrency())) {
    for (unsigned i = 1; i < threads_; ++i) workers_.emplace_back([this] { work(); });
  }
  ~Pool() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& worker : workers_) worker.join();
  }
  unsigned threads() const { return threads_; }

  void run(int count, const std::function<void(int)>& task) {
    Call call;
    call.task = &task;
    call.count = count;
    std::unique_lock lock(mutex_);
    queue_.push_back(&call);
    lock.unlock();
    if (count > 1) wake_.notify_all();
    lock.lock();
    while (call.claimed < call.count) run_one(call, lock);  // the caller works on its own call
    call.all_finished.wait(lock, [&] { return call.finished == call.count; });
    if (call.error) std::rethrow_exception(call.error);
  }

private:
  // Claims the next index of `call` (lock held), runs it unlocked, records it (lock held again).
  void run_one(Call& call, std::unique_lock<std::mutex>& lock) {
    const int index = call.claimed++;
    if (call.claimed == call.count) queue_.erase(std::find(queue_.begin(), queue_.end(), &call));
    lock.unlock();
    std::exception_ptr error;
    try {
      (*call.task)(index);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !call.error) call.error = error;
    // The caller may return (and destroy `call`) as soon as the lock is released after this.
    if (++call.finished == call.count) call.all_finished.notify_all();
  }

  void work() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      run_one(*queue_.front(), lock);
    }
  }

  const unsigned threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Call*> queue_;  // calls with indices left to claim
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

// One thread, one queue: tasks run in the order queued.
class Background {
public:
  Background() : thread_([this] { work(); }) {}
  ~Background() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    thread_.join();
  }
  std::future<void> run(std::function<void()> task) {
    std::packaged_task<void()> packaged(std::move(task));
    std::future<void> done = packaged.get_future();
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(packaged));
    }
    wake_.notify_one();
    return done;
  }

private:
  void work() {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping, nothing left
      std::packaged_task<void()> task = std::move(queue_.front());
      queue_.pop_front();
      lock.unlock();
      task();  // an exception goes to the task's future
      lock.lock();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<void()>> queue_;
  bool stopping_ = false;
  std::thread thread_;  // last: started once the members it uses exist
};

Pool& pool() {
  static Pool instance;
  return instance;
}

}  // namespace

unsigned pool_threads() { return pool().threads(); }

std::future<void> run_in_background(std::function<void()> task) {
  static Background background;
  return background.run(std::move(task));
}

void parallel_for(int count, const std::function<void(int)>& task) {
  if (count <= 0) return;
  if (count == 1) return task(0);
  pool().run(count, task);
}

}  // namespace shadelab
