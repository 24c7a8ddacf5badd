#pragma once
// A test that sets OpenMP's thread count leaves it as it found it: later tests in the same
// program then run on the count the program was started with (OMP_NUM_THREADS).
#include <omp.h>

namespace periship::test {

class ThreadCount {
 public:
  ThreadCount() : saved_(omp_get_max_threads()) {}
  explicit ThreadCount(int threads) : ThreadCount() { set(threads); }
  ~ThreadCount() { omp_set_num_threads(saved_); }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;
  void set(int threads) const { omp_set_num_threads(threads); }

 private:
  int saved_;
};

}  // namespace periship::test
