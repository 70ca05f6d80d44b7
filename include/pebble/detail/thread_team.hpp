#pragma once
// A fixed team of threads that runs one task at a time on every member; the calling thread is
// member 0. The phases of a time step follow each other within microseconds, so between tasks a
// worker spins for a short while before it sleeps on an atomic: a running simulation pays no
// system call per phase, an idle one burns no CPU.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>
#include <utility>
#include <vector>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace pebble::detail {

class thread_team {
 public:
  /// `size` members: the caller and size - 1 workers started here (size >= 1).
  explicit thread_team(unsigned size) : size_(size), errors_(size) {
    workers_.reserve(size - 1);
    for (unsigned member = 1; member < size; ++member)
      workers_.emplace_back([this, member] { serve(member); });
  }
  ~thread_team() {
    stopping_.store(true);
    start_next();
    for (std::thread& w : workers_) w.join();
  }
  thread_team(const thread_team&) = delete;
  thread_team& operator=(const thread_team&) = delete;

  unsigned size() const noexcept { return size_; }

  /// Calls task(member) on every member and returns when all have returned; then rethrows the
  /// exception of the lowest member that threw, if any.
  template <class Task>
  void run(Task& task) {
    task_ = &task;
    call_ = [](void* t, unsigned member) { (*static_cast<Task*>(t))(member); };
    pending_.store(size_ - 1);
    start_next();
    attempt(0);
    for (unsigned left; (left = pending_.load()) != 0;) await_change(pending_, left, caller_asleep_);
    for (std::exception_ptr& e : errors_)
      if (e) std::rethrow_exception(std::exchange(e, nullptr));
  }

 private:
  using clock = std::chrono::steady_clock;
  /// How long a waiting thread spins before it sleeps: longer than the gap between two phases
  /// of a step, much shorter than a pause for output.
  static constexpr std::chrono::microseconds spin_time{500};

  static void relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
  }

  /// Returns once `value` differs from `seen`: spins, then sleeps, counting itself in `asleep`
  /// so that whoever changes the value knows to wake it.
  template <class T>
  static void await_change(std::atomic<T>& value, T seen, std::atomic<unsigned>& asleep) {
    const auto give_up = clock::now() + spin_time;
    for (unsigned k = 1;; ++k) {
      if (value.load() != seen) return;
      relax();
      if (k % 256 == 0 && clock::now() > give_up) break;
    }
    asleep.fetch_add(1);  // sequentially consistent: a change after this sees the sleeper
    while (value.load() == seen) value.wait(seen);
    asleep.fetch_sub(1);
  }
  template <class T>
  static void wake(std::atomic<T>& value, const std::atomic<unsigned>& asleep) {
    if (asleep.load() > 0) value.notify_all();
  }

  void start_next() {
    generation_.fetch_add(1);
    wake(generation_, workers_asleep_);
  }

  void attempt(unsigned member) noexcept {
    try {
      call_(task_, member);
    } catch (...) {
      errors_[member] = std::current_exception();
    }
  }

  void serve(unsigned member) {
    std::uint64_t seen = 0;
    for (;;) {
      await_change(generation_, seen, workers_asleep_);
      seen = generation_.load();
      if (stopping_.load()) return;
      attempt(member);
      if (pending_.fetch_sub(1) == 1) wake(pending_, caller_asleep_);
    }
  }

  unsigned size_;
  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;  // one per member
  void* task_ = nullptr;
  void (*call_)(void*, unsigned) = nullptr;
  std::atomic<std::uint64_t> generation_{0};  // bumped to start a task
  std::atomic<unsigned> pending_{0};          // workers still running the task
  std::atomic<unsigned> workers_asleep_{0}, caller_asleep_{0};
  std::atomic<bool> stopping_{false};
};

/// The team of a simulation, or none for one thread. A copy of a simulation runs on a team of
/// its own of the same size.
class team_handle {
 public:
  team_handle() = default;
  team_handle(const team_handle& other) { resize(other.size()); }
  team_handle& operator=(const team_handle& other) {
    if (this != &other) resize(other.size());
    return *this;
  }
  team_handle(team_handle&&) noexcept = default;
  team_handle& operator=(team_handle&&) noexcept = default;
  ~team_handle() = default;

  /// Starts a team of n members (stopping the current one); none for n = 1.
  void resize(unsigned n) {
    team_.reset();
    if (n > 1) team_ = std::make_unique<thread_team>(n);
  }
  unsigned size() const noexcept { return team_ ? team_->size() : 1; }

  /// Runs task(member) on every member, or task(0) on the caller when there is no team.
  template <class Task>
  void run(Task& task) {
    if (team_)
      team_->run(task);
    else
      task(0u);
  }

 private:
  std::unique_ptr<thread_team> team_;
};

}  // namespace pebble::detail
