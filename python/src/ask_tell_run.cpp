#include "python/src/ask_tell_run.hpp"

#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <vector>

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
      journaled_(hand_over_, journal_),
      budget_(journaled_, budget),
      metrics_(problem_, metrics_every, algorithm_.get()) {
  budget_.add_observer(metrics_);
}

AskTellRun::~AskTellRun() {
  if (in_forked_child()) {
    // Reachable from a static, so never destroyed: not even at exit.
    static auto* const kept = new std::vector<std::unique_ptr<Rendezvous>>;
    kept->push_back(std::move(rendezvous_));
    return;
  }
  {
    const std::lock_guard<std::mutex> lock(rendezvous_->mutex);
    cancelled_ = true;
  }
  rendezvous_->changed.notify_all();
  if (rendezvous_->thread.joinable()) rendezvous_->thread.join();
}

bool AskTellRun::in_forked_child() const {
  return rendezvous_->thread.joinable() && getpid() != rendezvous_->process;
}

void AskTellRun::require_threads_process() const {
  if (in_forked_child())
    throw std::runtime_error("this run's algorithm thread is in the process that started it (pid " +
                             std::to_string(rendezvous_->process) +
                             "), not in this child of fork(): start a new run here");
}

bool AskTellRun::done() const {
  require_threads_process();
  const std::lock_guard<std::mutex> lock(rendezvous_->mutex);
  return state_ == State::finished;
}

void AskTellRun::require_between_batches() const {
  require_threads_process();
  const std::lock_guard<std::mutex> lock(rendezvous_->mutex);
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

const EvaluationJournal& AskTellRun::journal() const {
  require_between_batches();
  return journal_;
}

void AskTellRun::run_algorithm() {
  State end = State::finished;
  try {
    algorithm_->run(budget_);
    if (journaled_.replaying()) throw JournalMismatch("checkpoint does not match this run/build: the run ended early");
    metrics_.finish();
  } catch (const RunCancelled&) {
    return;  // nobody waits
  } catch (...) {
    error_ = std::current_exception();
    end = State::failed;
  }
  {
    const std::lock_guard<std::mutex> lock(rendezvous_->mutex);
    state_ = end;
  }
  rendezvous_->changed.notify_all();
}

void AskTellRun::hand_over(const GenomeMatrix& genomes, Evaluations& out) {
  std::unique_lock<std::mutex> lock(rendezvous_->mutex);
  if (cancelled_) throw RunCancelled();
  asked_ = &genomes;
  handed_out_ = false;
  answer_ = &out;
  state_ = State::asking;
  rendezvous_->changed.notify_all();
  rendezvous_->changed.wait(lock, [&] { return state_ != State::asking || cancelled_; });
  if (cancelled_) throw RunCancelled();
}

void AskTellRun::wait_for_algorithm(std::unique_lock<std::mutex>& lock, const Poll& poll) {
  while (state_ == State::working) {
    if (rendezvous_->changed.wait_for(lock, std::chrono::milliseconds(50), [&] { return state_ != State::working; }))
      break;
    lock.unlock();
    poll();  // may throw: the lock is released, the run unchanged
    lock.lock();
  }
  if (state_ == State::failed) std::rethrow_exception(error_);
}

void AskTellRun::start(std::unique_lock<std::mutex>&) {
  if (state_ != State::not_started) return;
  state_ = State::working;
  rendezvous_->process = getpid();
  rendezvous_->thread = std::thread([this] { run_algorithm(); });
}

void AskTellRun::resume(EvaluationJournal journal, const Poll& poll) {
  require_threads_process();
  std::unique_lock<std::mutex> lock(rendezvous_->mutex);
  if (state_ != State::not_started) throw std::logic_error("resume(): the run has started already");
  journal_ = std::move(journal);
  start(lock);
  wait_for_algorithm(lock, poll);
}

const GenomeMatrix* AskTellRun::ask(const Poll& poll) {
  require_threads_process();
  std::unique_lock<std::mutex> lock(rendezvous_->mutex);
  start(lock);
  wait_for_algorithm(lock, poll);
  if (state_ != State::asking) return nullptr;
  handed_out_ = true;
  return asked_;
}

void AskTellRun::tell(Evaluations outcomes, const Poll& poll) {
  require_threads_process();
  std::unique_lock<std::mutex> lock(rendezvous_->mutex);
  if (state_ == State::failed) std::rethrow_exception(error_);
  if (state_ != State::asking || !handed_out_)
    throw std::runtime_error(state_ == State::finished ? "tell(): the run is done, no batch is pending"
                                                       : "tell(): no batch is pending (ask() first)");
  if (outcomes.size() != asked_->rows())
    throw std::invalid_argument("tell(): " + std::to_string(outcomes.size()) + " evaluations for a batch of " +
                                std::to_string(asked_->rows()) + " genomes");
  *answer_ = std::move(outcomes);
  handed_out_ = false;
  state_ = State::working;
  rendezvous_->changed.notify_all();
  wait_for_algorithm(lock, poll);
}

}  // namespace serene
