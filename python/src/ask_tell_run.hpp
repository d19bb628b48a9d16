#pragma once
// An algorithm's run turned inside out for ask/tell: Algorithm::run keeps its
// own loop on a thread of its own, over an evaluator that hands each batch to
// ask() and waits until tell() brings its outcomes. The algorithm's order of
// work is unchanged, so a run asked and told the outcomes the task computes
// is the run its task binary makes with the same seed.
//
// At most one caller thread at a time (the Python module holds the GIL).
// Destroying the run while the algorithm waits ends its thread: the pending
// evaluation throws, Algorithm::run unwinds, the thread is joined.
//
// Every batch told is journaled (experiment/checkpoint/journal_evaluator.hpp), as a
// checkpointed run of a task binary journals it: the journal is the run's
// whole state, which a checkpoint saves and resume() replays.
//
// A child of fork() has a copy of the run but not its thread: every call
// there throws std::runtime_error, and the child's destructor neither joins
// that thread nor destroys what it waits on (a condition variable with a
// waiter that will never wake would block its destruction for ever).
#include <sys/types.h>

#include <condition_variable>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "algorithms/algorithm.hpp"
#include "experiment/checkpoint/journal_evaluator.hpp"
#include "experiment/metrics/metrics_log.hpp"

namespace serene {

class AskTellRun {
 public:
  // `metrics_every` evaluations between rows of the metrics history.
  AskTellRun(std::unique_ptr<Algorithm> algorithm, const ProblemInfo& problem, long budget, long metrics_every);
  ~AskTellRun();
  AskTellRun(const AskTellRun&) = delete;
  AskTellRun& operator=(const AskTellRun&) = delete;

  // Called about every 50 ms while ask() or tell() waits for the algorithm;
  // what it throws (the Python module: KeyboardInterrupt) leaves the wait,
  // and the run stays as it was.
  using Poll = std::function<void()>;

  // The batch the algorithm asks to have evaluated (the same one again until
  // it is told), or null once the run is done. Rethrows what the algorithm threw.
  const GenomeMatrix* ask(const Poll& poll);
  // The outcomes of the batch asked, row for row; waits until the algorithm
  // asks for the next batch or ends. Throws, with the batch still pending,
  // std::runtime_error (Python's RuntimeError: the call is out of order) if
  // none is or it was not asked since the last tell (a second tell is not the
  // next batch's), std::invalid_argument (ValueError) if the row count differs.
  void tell(Evaluations outcomes, const Poll& poll);

  // Before the first ask(): replays `journal` (a saved run's) through the
  // algorithm and waits until it asks for the batch after it, or ends. Throws
  // std::logic_error once the run has started, and rethrows the algorithm's
  // error: JournalMismatch when it asks for other genomes than the journal's.
  void resume(EvaluationJournal journal, const Poll& poll);
  // The batches told so far, read between batches only (as algorithm()).
  const EvaluationJournal& journal() const;

  bool done() const;
  long evaluations() const { return budget_.used(); }
  long budget() const { return budget_.budget(); }
  const ProblemInfo& problem() const { return problem_; }
  // Read between batches only, while the algorithm waits or after it ended;
  // std::logic_error while it works (after an interrupted ask() or tell()).
  const Algorithm& algorithm() const;
  const MetricsLog& metrics() const;

 private:
  enum class State { not_started, working, asking, finished, failed };

  // The evaluator the algorithm's budget calls, on the algorithm's thread.
  class HandOver : public BatchEvaluator {
   public:
    explicit HandOver(AskTellRun& run) : run_(run) {}
    const ProblemInfo& problem() const override { return run_.problem_; }
    void evaluate(const GenomeMatrix& genomes, Evaluations& out) override { run_.hand_over(genomes, out); }

   private:
    AskTellRun& run_;
  };

  // What the caller and the algorithm's thread meet on; a forked child keeps it, untouched, for ever.
  struct Rendezvous {
    std::mutex mutex;
    std::condition_variable changed;
    std::thread thread;
    pid_t process = 0;  // of the thread, once started
  };

  void hand_over(const GenomeMatrix& genomes, Evaluations& out);
  void run_algorithm();
  // Throws std::runtime_error in a child of fork() made once the thread started.
  void require_threads_process() const;
  bool in_forked_child() const;
  // Starts the algorithm's thread if it has not started.
  void start(std::unique_lock<std::mutex>& lock);
  // Waits, polling, while the algorithm works; then rethrows its error if it failed.
  void wait_for_algorithm(std::unique_lock<std::mutex>& lock, const Poll& poll);
  void require_between_batches() const;

  ProblemInfo problem_;
  std::unique_ptr<Algorithm> algorithm_;
  HandOver hand_over_;
  EvaluationJournal journal_;
  JournalEvaluator journaled_;
  EvaluationBudget budget_;
  MetricsLog metrics_;

  std::unique_ptr<Rendezvous> rendezvous_ = std::make_unique<Rendezvous>();
  State state_ = State::not_started;
  bool cancelled_ = false;
  const GenomeMatrix* asked_ = nullptr;
  bool handed_out_ = false;  // ask() returned the pending batch since the last tell()
  Evaluations* answer_ = nullptr;
  std::exception_ptr error_;
};

}  // namespace serene
