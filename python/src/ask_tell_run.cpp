#include "python/src/ask_tell_run.hpp"

#include <chrono>
#include <stdexcept>
#include <string>

namespace serene {

namespace {

// Thrown into the algorithm's thread when the run is destroyed mid-way.
struct RunCancelled {};

}  // namespace

AskTellRun::AskTellRun(std::unique_ptr<Algorithm> algorithm, const ProblemInfo& problem, long budget,
                       long metrics_every)
    : problem_(problem),
      algorithm_(std::move(algorithm)),
      hand_over_(*this),
      budget_(hand_over_, budget),
      metrics_(problem_, metrics_every, algorithm_.get()) {
  budget_.add_observer(metrics_);
}

AskTellRun::~AskTellRun() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    cancelled_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable()) thread_.join();
}

bool AskTellRun::done() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return state_ == State::finished;
}

void AskTellRun::require_between_batches() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (state_ == State::working)
    throw std::logic_error("the algorithm is still working on its next batch (ask() waits for it)");
}

const Algorithm& AskTellRun::algorithm() const {
  require_between_batches();
  return *algorithm_;
}

const MetricsLog& AskTellRun::metrics() const {
  require_between_batches();
  return metrics_;
}

void AskTellRun::run_algorithm() {
  State end = State::finished;
  try {
    algorithm_->run(budget_);
    metrics_.finish();
  } catch (const RunCancelled&) {
    return;  // nobody waits
  } catch (...) {
    error_ = std::current_exception();
    end = State::failed;
  }
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    state_ = end;
  }
  changed_.notify_all();
}

void AskTellRun::hand_over(const GenomeMatrix& genomes, Evaluations& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (cancelled_) throw RunCancelled();
  asked_ = &genomes;
  answer_ = &out;
  state_ = State::asking;
  changed_.notify_all();
  changed_.wait(lock, [&] { return state_ != State::asking || cancelled_; });
  if (cancelled_) throw RunCancelled();
}

void AskTellRun::wait_for_algorithm(std::unique_lock<std::mutex>& lock, const Poll& poll) {
  while (state_ == State::working) {
    if (changed_.wait_for(lock, std::chrono::milliseconds(50), [&] { return state_ != State::working; })) break;
    lock.unlock();
    poll();  // may throw: the lock is released, the run unchanged
    lock.lock();
  }
  if (state_ == State::failed) std::rethrow_exception(error_);
}

const GenomeMatrix* AskTellRun::ask(const Poll& poll) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (state_ == State::not_started) {
    state_ = State::working;
    thread_ = std::thread([this] { run_algorithm(); });
  }
  wait_for_algorithm(lock, poll);
  return state_ == State::asking ? asked_ : nullptr;
}

void AskTellRun::tell(Evaluations outcomes, const Poll& poll) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (state_ == State::failed) std::rethrow_exception(error_);
  if (state_ != State::asking)
    throw std::invalid_argument(state_ == State::finished ? "tell(): the run is done, no batch is pending"
                                                          : "tell(): no batch is pending (ask() first)");
  if (outcomes.size() != asked_->rows())
    throw std::invalid_argument("tell(): " + std::to_string(outcomes.size()) + " evaluations for a batch of " +
                                std::to_string(asked_->rows()) + " genomes");
  *answer_ = std::move(outcomes);
  state_ = State::working;
  changed_.notify_all();
  wait_for_algorithm(lock, poll);
}

}  // namespace serene
