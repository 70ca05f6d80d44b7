#pragma once
// A fixed team of threads that runs a task's lanes: task(lane) once for every lane in
// [0, lanes), each lane claimed by whichever member is free (the calling thread is a member).
// A member the system has descheduled holds up only the lane it is in: the others take the
// lanes it has not claimed, and the task ends when every lane is done, without waiting for a
// member that never woke for it. The phases of a time step follow each other within
// microseconds, so a waiting member spins for a short while before it sleeps on an atomic: a
// running simulation pays no system call per phase, an idle one burns no CPU.
#include <algorithm>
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

/// Whether a team's tasks run on all its members or on the caller alone, chosen from their
/// measured times. On a machine where another process holds a core, a member is descheduled
/// for whole time slices: a task waits on the lane it holds, or the caller runs the lanes of a
/// member that never woke; the caller alone is then faster. Running together, the team watches
/// for those stalls (a task whose caller took another member's lane, or waited on the others
/// longer than it worked) and, when more than one task in stall_share of a window stalled,
/// probes the other way for a short window and keeps whichever had the shorter mean task (the
/// team only when it is faster by team_margin). On a quiet machine nothing stalls and nothing
/// is probed, so the team pays no probe at all. Running alone, it probes the team after every window; a probe that loses doubles the next
/// window (up to longest_window), so that a lasting competitor costs the probes less than
/// probe / longest_window of the run; one that wins resets it. Who runs a lane never changes
/// what it computes, so the choice changes no result.
class team_pacing {
 public:
  using duration = std::chrono::steady_clock::duration;
  static constexpr unsigned shortest_window = 1024, longest_window = 65536, probe = 512,
                            stall_share = 8;
  static constexpr double team_margin = 0.1;

  bool alone() const noexcept { return alone_; }

  /// Counts a task of `time`; `stalled`: run together, it waited on a stalled member.
  void record(duration time, bool stalled) noexcept {
    total_ += time;
    stalls_ += stalled;
    if (++count_ < (probing_ ? probe : window_)) return;
    const duration mean = total_ / count_;
    const bool stalling = stalls_ * stall_share > count_;
    total_ = duration::zero();
    count_ = stalls_ = 0;
    if (probing_) {  // the probed way becomes the chosen one if it was faster
      probing_ = false;
      // The team must be faster by a tenth: alone the caller never waits on a descheduled
      // member, so when the two are close alone is the safer choice.
      const bool won =
          alone_ ? mean < mean_[0] * (1 + team_margin) : mean * (1 + team_margin) < mean_[1];
      if (won) {
        window_ = shortest_window;
      } else {
        alone_ = !alone_;
        window_ = std::min(2 * window_, longest_window);
      }
    } else if (alone_ || stalling) {  // probe the other way
      mean_[alone_] = mean;
      alone_ = !alone_;
      probing_ = true;
    }
  }

 private:
  duration mean_[2] = {};  // the chosen way's last mean task: [0] together, [1] alone
  duration total_ = duration::zero();
  unsigned count_ = 0, stalls_ = 0, window_ = shortest_window;
  bool alone_ = false, probing_ = false;
};

class thread_team {
 public:
  /// Most lanes a task may have.
  static constexpr unsigned max_lanes = 1024;

  /// `size` members: the caller and size - 1 workers started here (size >= 1).
  explicit thread_team(unsigned size)
      : size_(size),
        errors_(max_lanes),
        claimed_(std::make_unique<std::atomic<std::uint32_t>[]>(max_lanes)) {
    workers_.reserve(size - 1);
    for (unsigned member = 1; member < size; ++member)
      workers_.emplace_back([this, member] { serve(member); });
  }
  ~thread_team() {
    stopping_.store(true);
    publish(0);
    for (std::thread& w : workers_) w.join();
  }
  thread_team(const thread_team&) = delete;
  thread_team& operator=(const thread_team&) = delete;

  unsigned size() const noexcept { return size_; }

  /// Calls task(lane) for every lane in [0, lanes) (at most max_lanes), on any members, and
  /// returns when all have returned; then rethrows the exception of the lowest lane that threw,
  /// if any. Member m first runs its own lanes (m, m + size, ...), so that a lane's data stays
  /// in one core's cache from task to task, then takes the lanes others have not started.
  template <class Task>
  void run(unsigned lanes, Task& task) {
    const clock::time_point start = clock::now();
    const bool stalled =
        pacing_.alone() ? (run_alone(lanes, task), false) : run_together(lanes, task, start);
    pacing_.record(clock::now() - start, stalled);
    std::exception_ptr first;
    for (unsigned lane = 0; lane < lanes; ++lane)
      if (errors_[lane] && !first)
        first = std::exchange(errors_[lane], nullptr);
      else
        errors_[lane] = nullptr;
    if (first) std::rethrow_exception(first);
  }

 private:
  using clock = std::chrono::steady_clock;
  /// How long a waiting thread spins before it sleeps: longer than the gap between two phases
  /// of a step, much shorter than a pause for output or a time slice of the system.
  static constexpr std::chrono::microseconds spin_time{50};

  template <class Task>
  void run_alone(unsigned lanes, Task& task) noexcept {
    for (unsigned lane = 0; lane < lanes; ++lane) {
      try {
        task(lane);
      } catch (...) {
        errors_[lane] = std::current_exception();
      }
    }
  }

  /// Runs the task on the team; returns whether it stalled: the caller ran lanes of another
  /// member (who had not woken), or waited on the others longer than it worked itself.
  template <class Task>
  bool run_together(unsigned lanes, Task& task, clock::time_point start) {
    task_.store(&task);
    call_.store([](void* t, unsigned lane) { (*static_cast<Task*>(t))(lane); });
    done_.store(0);
    publish(lanes);
    const unsigned ran = work(0, generation_.load());
    if (done_.load() == lanes) return ran > (lanes + size_ - 1) / size_;
    const clock::time_point worked = clock::now();
    for (unsigned done; (done = done_.load()) != lanes;) await_change(done_, done, caller_asleep_);
    return clock::now() - worked > worked - start;
  }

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
      if (k % 64 == 0 && clock::now() > give_up) break;
    }
    asleep.fetch_add(1);  // sequentially consistent: a change after this sees the sleeper
    while (value.load() == seen) value.wait(seen);
    asleep.fetch_sub(1);
  }
  template <class T>
  static void wake(std::atomic<T>& value, const std::atomic<unsigned>& asleep) {
    if (asleep.load() > 0) value.notify_all();
  }

  /// Opens task `generation` of `lanes` lanes: each lane is marked unclaimed in it (claimed in
  /// the one before), then the generation is announced. The last task has ended, so no member
  /// claims while the marks are set.
  void publish(unsigned lanes) {
    const std::uint32_t generation = generation_.load() + 1;
    for (unsigned lane = 0; lane < lanes; ++lane) claimed_[lane].store(generation - 1);
    lanes_.store(lanes);
    generation_.store(generation);
    wake(generation_, workers_asleep_);
  }

  /// Runs lane `lane` of the task of `generation` if no member has claimed it. A claim moves
  /// the lane's mark from generation - 1 to generation: a member still holding an older
  /// generation finds another mark and cannot claim, so it never calls a task that has ended.
  /// Returns whether it ran the lane.
  bool attempt(unsigned lane, std::uint32_t generation) noexcept {
    std::uint32_t unclaimed = generation - 1;
    if (claimed_[lane].load() != unclaimed ||
        !claimed_[lane].compare_exchange_strong(unclaimed, generation))
      return false;
    try {
      call_.load()(task_.load(), lane);
    } catch (...) {
      errors_[lane] = std::current_exception();
    }
    if (done_.fetch_add(1) + 1 == lanes_.load()) wake(done_, caller_asleep_);
    return true;
  }

  /// Member `member`'s part of the task of `generation`: its own lanes, then, from the last,
  /// those the others have not claimed. Returns how many lanes it ran.
  unsigned work(unsigned member, std::uint32_t generation) noexcept {
    const unsigned lanes = std::min(lanes_.load(), max_lanes);
    unsigned ran = 0;
    for (unsigned lane = member; lane < lanes; lane += size_) ran += attempt(lane, generation);
    for (unsigned lane = lanes; lane-- > 0;)
      if (lane % size_ != member) ran += attempt(lane, generation);
    return ran;
  }

  void serve(unsigned member) {
    std::uint32_t seen = 0;
    for (;;) {
      await_change(generation_, seen, workers_asleep_);
      seen = generation_.load();
      if (stopping_.load()) return;
      work(member, seen);
    }
  }

  unsigned size_;
  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;                 // one per lane
  std::unique_ptr<std::atomic<std::uint32_t>[]> claimed_;  // per lane: the last claiming generation
  std::atomic<void*> task_{nullptr};
  std::atomic<void (*)(void*, unsigned)> call_{nullptr};
  std::atomic<unsigned> lanes_{0};
  std::atomic<std::uint32_t> generation_{0};  // bumped to open a task
  std::atomic<unsigned> done_{0};             // lanes of the task that have returned
  std::atomic<unsigned> workers_asleep_{0}, caller_asleep_{0};
  std::atomic<bool> stopping_{false};
  team_pacing pacing_;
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

  /// Runs task(lane) for every lane in [0, lanes), on the team or, without one, in order on
  /// the caller.
  template <class Task>
  void run(unsigned lanes, Task& task) {
    if (team_)
      team_->run(lanes, task);
    else
      for (unsigned lane = 0; lane < lanes; ++lane) task(lane);
  }

 private:
  std::unique_ptr<thread_team> team_;
};

}  // namespace pebble::detail
