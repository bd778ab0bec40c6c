#include "kernel/core/progress.h"

#include <algorithm>

namespace gestalt {
namespace {

std::atomic<bool> gCancel{false};
static_assert(std::atomic<bool>::is_always_lock_free, "RequestCancel must be async-signal-safe");
thread_local ProgressScope* tScope = nullptr;
thread_local ProgressStage* tStage = nullptr;

std::chrono::steady_clock::duration Seconds(double s) {
  return std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

Cancelled::Cancelled() : Error("cancelled") {}

ProgressScope::ProgressScope(ProgressListener listener)
    : listener_(std::move(listener)), outer_(tScope), nextPoll_(Clock::now()), nextReport_(Clock::now()) {
  tScope = this;
}

ProgressScope::~ProgressScope() { tScope = outer_; }

void RequestCancel() noexcept { gCancel.store(true, std::memory_order_relaxed); }
void ClearCancel() noexcept { gCancel.store(false, std::memory_order_relaxed); }
bool CancelRequested() noexcept { return gCancel.load(std::memory_order_relaxed); }

void Checkpoint() {
  if (CancelRequested()) throw Cancelled();
  ProgressScope* s = tScope;
  if (s == nullptr || s->busy_) return;
  const ProgressScope::Clock::time_point now = ProgressScope::Clock::now();
  if (now < s->nextPoll_) return;
  s->nextPoll_ = now + Seconds(kProgressPollSeconds);
  s->busy_ = true;
  struct Unbusy {
    ProgressScope* s;
    ~Unbusy() { s->busy_ = false; }
  } unbusy{s};
  if (s->listener_.report && tStage != nullptr && now >= s->nextReport_) {
    s->nextReport_ = now + Seconds(s->listener_.reportSeconds);
    s->listener_.report(tStage->Name(), tStage->Fraction());
  }
  if (s->listener_.cancel && s->listener_.cancel()) {
    RequestCancel();
    throw Cancelled();
  }
}

ProgressStage::ProgressStage(std::string_view name, std::size_t total) : name_(name), total_(total), outer_(tStage) {
  tStage = this;
}

ProgressStage::~ProgressStage() { tStage = outer_; }

void ProgressStage::Advance(std::size_t steps) {
  Add(steps);
  Checkpoint();
}

double ProgressStage::Fraction() const {
  if (total_ == 0) return 1.0;
  return std::min(1.0, static_cast<double>(done_.load(std::memory_order_relaxed)) / static_cast<double>(total_));
}

}  // namespace gestalt
