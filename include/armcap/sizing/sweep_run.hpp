#pragma once
// Running a sweep's designs on every core: threads started once for the whole run, each taking
// the next design, and the results handed back in the designs' order, so the output never
// depends on the thread count and its memory never on the design count.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "armcap/sizing/sweep.hpp"

namespace armcap {

/// Which designs a run covers, as `sweep --shard K/N [--budget B]` asks: the K-th, (K + N)-th,
/// ... of every design, or of a Latin hypercube sample of B of them (latin_hypercube_designs).
class SweepSelection {
 public:
  /// `shard` 0-based, below `shards`; `budget` 0 for every design.
  SweepSelection(const SweepEvaluator& sweep, std::size_t shard, std::size_t shards,
                 std::size_t budget);
  /// The designs of the whole selection (every shard): the sweep's count, or the sample's.
  std::size_t total() const { return total_; }
  /// This shard's designs.
  std::size_t size() const;
  /// The sweep index of this shard's design number `position` (0-based).
  std::size_t design(std::size_t position) const;

 private:
  std::size_t shard_, shards_, total_;
  std::vector<std::size_t> sampled_;  // empty: every design
};

/// A design evaluated and rendered (its JSON line): what is handed back, in order.
struct RenderedDesign {
  std::size_t index = 0;
  bool feasible = false;
  std::string line;
};

/// Evaluates designs on a pool of threads kept for its lifetime (the system may give fewer than
/// asked; the calling thread works where it gives none). Thread-safe to use from one thread.
class SweepRunner {
 public:
  SweepRunner(const SweepEvaluator& sweep, unsigned threads);
  ~SweepRunner();
  SweepRunner(const SweepRunner&) = delete;
  SweepRunner& operator=(const SweepRunner&) = delete;

  /// The threads that evaluate (those the system gave; at least 1).
  unsigned threads() const;
  /// The threads asked for.
  unsigned asked() const { return asked_; }

  /// Evaluates `selection`'s designs at positions `from` to `to` (excluded; `to` beyond the
  /// selection's size stops at its end), each rendered by `render` on the thread that evaluated
  /// it (a JSON line), and hands `emit` every rendered design in order on the calling thread.
  /// The first exception of `render`, of an evaluation or of `emit` stops the run and is thrown
  /// here.
  void run(const SweepSelection& selection, std::size_t from, std::size_t to,
           const std::function<std::string(const DesignResult&)>& render,
           const std::function<void(const RenderedDesign&)>& emit);
  /// The designs the threads evaluate between two hand-overs: a caller taking designs a few at
  /// a time (Python's sweep iterator) keeps every thread busy by asking this many.
  std::size_t block() const;

 private:
  struct Pool;
  const SweepEvaluator& sweep_;
  unsigned asked_;
  std::unique_ptr<Pool> pool_;
};

}  // namespace armcap
