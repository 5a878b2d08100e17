// A sweep's designs on a pool of threads, handed back in order.

#include "armcap/sizing/sweep_run.hpp"

#include <sys/mman.h>
#include <algorithm>

#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <new>
#include <system_error>
#include <thread>
#include <utility>

namespace armcap {

SweepSelection::SweepSelection(const SweepEvaluator& sweep, std::size_t shard, std::size_t shards,
                               std::size_t budget)
    : shard_(shard), shards_(shards) {
  if (budget > 0) sampled_ = latin_hypercube_designs(sweep, budget);
  total_ = budget > 0 ? sampled_.size() : sweep.count();
}

std::size_t SweepSelection::size() const {
  return total_ > shard_ ? (total_ - shard_ + shards_ - 1) / shards_ : 0;
}

std::size_t SweepSelection::design(std::size_t position) const {
  const std::size_t j = shard_ + position * shards_;
  return sampled_.empty() ? j : sampled_[j];
}

// The run in progress, a block of positions at a time: the caller publishes a block, every
// thread (the caller too) takes its next position from one atomic counter until none is left and
// stores the result in the block's slot for it, and when the last worker is done the caller hands
// the block's results back in order. The threads wait between blocks, kept for the whole run:
// the only synchronization is a start and an end a block.
struct SweepRunner::Pool {
  std::mutex mutex;
  std::condition_variable start, finished;
  std::vector<std::thread> threads;
  bool stopping = false;
  std::size_t generation = 0;  // blocks published
  unsigned remaining = 0;      // workers not done with the current block
  // The block.
  const SweepEvaluator* sweep = nullptr;
  const SweepSelection* selection = nullptr;
  const std::function<std::string(const DesignResult&)>* render = nullptr;
  std::size_t first = 0, count = 0;
  std::atomic<std::size_t> next{0};
  std::vector<RenderedDesign> slots;
  std::exception_ptr error;

  void work() {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        const DesignResult r = sweep->evaluate(selection->design(first + i));
        slots[i] = {r.index, r.feasible, (*render)(r)};
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = count;  // the others stop at their next design
      }
    }
  }

  void serve() {
    std::size_t seen = 0;
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mutex);
        start.wait(lock, [&] { return stopping || generation != seen; });
        if (stopping) return;
        seen = generation;
      }
      work();
      const std::lock_guard<std::mutex> lock(mutex);
      if (--remaining == 0) finished.notify_one();
    }
  }
};

SweepRunner::SweepRunner(const SweepEvaluator& sweep, unsigned threads)
    : sweep_(sweep), asked_(std::max(1u, threads)), pool_(std::make_unique<Pool>()) {
  if (asked_ < 2) return;  // one thread: the caller's
  // The window of results first: threads asked beyond what the address space holds take it all
  // (8 MiB of stack each), and what is allocated after them may find none.
  pool_->slots.resize(256 * static_cast<std::size_t>(asked_));
  // And 1 GiB of address space held while the threads are made, given back for their work: a
  // limit the threads reach (ulimit -v) leaves that much for the evaluations' own memory, a few
  // MiB for each of the hundreds of threads such a limit allows (a design with heat networks
  // holds its cycles' heat while it bisects; 256 MiB ran out now and then).
  constexpr std::size_t kReserve = std::size_t{1} << 30;
  struct Reserve {
    std::size_t bytes;
    void* block = ::mmap(nullptr, bytes, PROT_NONE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    ~Reserve() {
      if (block != MAP_FAILED) ::munmap(block, bytes);
    }
  } reserve{kReserve};
  // The caller evaluates too: asked - 1 workers beside it.
  pool_->sweep = &sweep_;
  for (unsigned t = 1; t < asked_; ++t) {
    try {
      pool_->threads.emplace_back([this] { pool_->serve(); });
    } catch (const std::system_error&) {
      break;  // no more threads (a process or memory limit): fewer do the work
    } catch (const std::bad_alloc&) {
      break;  // no memory for another thread's state
    }
  }
}

SweepRunner::~SweepRunner() {
  {
    const std::lock_guard<std::mutex> lock(pool_->mutex);
    pool_->stopping = true;
  }
  pool_->start.notify_all();
  for (std::thread& t : pool_->threads) t.join();
}

unsigned SweepRunner::threads() const {
  return static_cast<unsigned>(pool_->threads.size()) + 1;
}

std::size_t SweepRunner::block() const {
  return pool_->threads.empty() ? 1 : pool_->slots.size();
}

void SweepRunner::run(const SweepSelection& selection, std::size_t from, std::size_t to,
                      const std::function<std::string(const DesignResult&)>& render,
                      const std::function<void(const RenderedDesign&)>& emit) {
  const std::size_t end = std::min(to, selection.size());
  Pool& p = *pool_;
  if (p.threads.empty()) {
    for (std::size_t position = from; position < end; ++position) {
      const DesignResult r = sweep_.evaluate(selection.design(position));
      emit({r.index, r.feasible, render(r)});
    }
    return;
  }
  p.selection = &selection;
  p.render = &render;
  const std::size_t block = p.slots.size();
  for (std::size_t done = from; done < end;) {
    {
      const std::lock_guard<std::mutex> lock(p.mutex);
      p.first = done;
      p.count = std::min(block, end - done);
      p.next = 0;
      p.remaining = static_cast<unsigned>(p.threads.size());
      ++p.generation;
    }
    p.start.notify_all();
    p.work();
    {
      std::unique_lock<std::mutex> lock(p.mutex);
      p.finished.wait(lock, [&] { return p.remaining == 0; });
    }
    if (p.error) std::rethrow_exception(std::exchange(p.error, nullptr));
    for (std::size_t i = 0; i < p.count; ++i) emit(p.slots[i]);
    done += p.count;
  }
}

}  // namespace armcap
