// Progress and cancellation of long operations.
//
// A long operation (CSG evaluation, exact booleans, fine tessellations, level sets, octrees,
// hidden-line removal) calls Checkpoint() every few milliseconds of work and names its stages
// with ProgressStage. Whoever starts an operation may install a ProgressListener on its thread
// (ProgressScope): checkpoints on that thread ask it at most every kProgressPollSeconds whether
// to stop, and report the innermost stage's fraction done. Checkpoints on other threads (TBB
// workers) only read the cancel flag. Cancellation is process-wide (RequestCancel is
// async-signal-safe: the command line's SIGINT handler calls it) so it reaches every worker:
// the next checkpoint throws Cancelled, which unwinds like any error; writers write a
// temporary file and rename it, so nothing half-written is left.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <string_view>

#include "kernel/core/error.h"

namespace gestalt {

// Thrown by a checkpoint once cancellation was requested; what() is "cancelled".
class Cancelled : public Error {
 public:
  Cancelled();
};

// Checkpoints on a listening thread ask the listener at most this often (seconds).
inline constexpr double kProgressPollSeconds = 0.02;

struct ProgressListener {
  // The innermost stage on the listening thread and its fraction done (0..1), at most every
  // reportSeconds. Called from a checkpoint: it must not start gestalt operations.
  std::function<void(std::string_view stage, double fraction)> report;
  // Asked at most every kProgressPollSeconds; true cancels (RequestCancel) and throws Cancelled.
  std::function<bool()> cancel;
  double reportSeconds = 0.1;
};

// Listens to the operations this thread runs while it lives; scopes nest (the innermost listens).
class ProgressScope {
 public:
  explicit ProgressScope(ProgressListener listener);
  ~ProgressScope();
  ProgressScope(const ProgressScope&) = delete;
  ProgressScope& operator=(const ProgressScope&) = delete;

 private:
  friend void Checkpoint();
  using Clock = std::chrono::steady_clock;
  ProgressListener listener_;
  ProgressScope* outer_;
  Clock::time_point nextPoll_;
  Clock::time_point nextReport_;
  bool busy_ = false;  // inside the listener (no recursion)
};

// Asks every running operation to stop at its next checkpoint (async-signal-safe).
void RequestCancel() noexcept;
// Withdraws a request (after the Cancelled it caused was handled).
void ClearCancel() noexcept;
bool CancelRequested() noexcept;

// Throws Cancelled when cancellation was requested; on a listening thread, asks the listener
// (at most every kProgressPollSeconds) after reporting progress to it.
void Checkpoint();

// A named stage of `total` steps, innermost on the thread that made it while it lives. Advance
// may be called from any thread (the count is atomic) and checkpoints; Add only counts.
class ProgressStage {
 public:
  ProgressStage(std::string_view name, std::size_t total);
  ~ProgressStage();
  ProgressStage(const ProgressStage&) = delete;
  ProgressStage& operator=(const ProgressStage&) = delete;

  void Advance(std::size_t steps = 1);
  // Counts steps without a checkpoint (for threads that must not throw: std::thread bodies).
  void Add(std::size_t steps = 1) noexcept { done_.fetch_add(steps, std::memory_order_relaxed); }
  std::string_view Name() const { return name_; }
  double Fraction() const;

 private:
  std::string_view name_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  ProgressStage* outer_;
};

}  // namespace gestalt
