// One process-wide set of worker threads for data-parallel loops (the metrics' row bands).
// Started on first use and kept until exit: a grade computes metrics for hundreds of small views,
// and starting threads for each call cost more than filtering a 128x128 view.
#pragma once
#include <functional>
#include <future>

namespace shadelab {

// Threads that run tasks, the calling thread included: hardware_concurrency(), at least 1.
unsigned pool_threads();

// Calls task(i) once for every i in [0, count) on the pool's workers and the calling thread and
// returns when all have finished. Safe from several threads at once and from inside a task: the
// caller runs its own tasks too, so a busy pool slows a call down but never blocks it. The first
// exception a task throws is rethrown here once every task has finished.
void parallel_for(int count, const std::function<void(int)>& task);

// Runs `task` on one long-lived background thread, after the tasks queued before it, and returns
// its future (the task's exception, if any, comes out of get()). For work that overlaps the
// caller's: a view's metrics while the worker renders the next view. The thread starts on first
// use and lives as long as the process; a task may call parallel_for.
std::future<void> run_in_background(std::function<void()> task);

}  // namespace shadelab
