// for_each_component (mechanics/component.h): every index once, the first ones started at once
// on different threads (a component list starts with its heavy bodies), and a task's exception
// rethrown to the caller after the other tasks have ended.
#include <gtest/gtest.h>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "mechanics/component.h"

namespace filosim {
namespace {

TEST(ForEachComponent, RunsEveryIndexOnce) {
  for (const std::size_t count :
       {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{97}}) {
    std::vector<std::atomic<int>> runs(count);
    for_each_component(count, [&](std::size_t i) { ++runs[i]; });
    for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(runs[i].load(), 1) << count << " " << i;
  }
}

// With two threads, tasks 0 and 1 each wait for the other to have started, so they can only
// both see it if they run at the same time, and neither may start after a later task has: a
// partitioner that gives both to one thread has the other thread work through the later
// indices first.
TEST(ForEachComponent, TheFirstTwoStartFirstAndTogetherOnTwoThreads) {
  const tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  tbb::task_arena arena(2);
  std::atomic<int> started{0}, later{0};
  std::vector<int> later_before(2, -1);
  std::vector<char> saw_the_other(2, 0);
  arena.execute([&] {
    for_each_component(10, [&](std::size_t i) {
      if (i >= 2) {
        ++later;
        return;
      }
      later_before[i] = later.load();
      ++started;
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (started.load() < 2 && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::yield();
      }
      saw_the_other[i] = started.load() == 2;
    });
  });
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(saw_the_other[i]) << i;
    EXPECT_EQ(later_before[i], 0) << i;
  }
  EXPECT_EQ(later.load(), 8);
}

TEST(ForEachComponent, RethrowsATasksExceptionAfterTheOthersEnd) {
  std::atomic<int> finished{0};
  EXPECT_THROW(for_each_component(50,
                                  [&](std::size_t i) {
                                    if (i == 3) throw std::runtime_error("task 3");
                                    ++finished;
                                  }),
               std::runtime_error);
  EXPECT_LE(finished.load(), 49);
  // Nothing of the call runs on after it has returned.
  const int after = finished.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(finished.load(), after);
}

}  // namespace
}  // namespace filosim
