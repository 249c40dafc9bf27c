#include "engine/result_queue.h"

#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

namespace ruda {
namespace {

TEST(ResultQueueTest, DeliversEveryResultExactlyOnceUnderConcurrency) {
  constexpr int kProducers = 4, kConsumers = 3, kPerProducer = 2000;
  constexpr int kTotal = kProducers * kPerProducer;
  ResultQueue queue;
  std::vector<std::atomic<int>> seen(kTotal);
  std::atomic<int> popped{0};

  std::vector<std::thread> threads;
  for (int p = 0; p < kProducers; ++p) {
    threads.emplace_back([&, p] {
      for (int i = 0; i < kPerProducer; ++i) {
        EvaluationResult r;
        r.index = p * kPerProducer + i;
        r.steps = r.index * 3;
        queue.push(std::move(r));
      }
    });
  }
  for (int c = 0; c < kConsumers; ++c) {
    threads.emplace_back([&] {
      while (popped.load() < kTotal) {
        auto r = queue.pop(std::chrono::milliseconds(5));
        if (!r) continue;
        EXPECT_EQ(r->steps, r->index * 3);
        seen[r->index].fetch_add(1);
        popped.fetch_add(1);
      }
    });
  }
  for (auto& t : threads) t.join();
  for (int i = 0; i < kTotal; ++i) EXPECT_EQ(seen[i].load(), 1) << "result " << i;
  EXPECT_FALSE(queue.try_pop().has_value());
}

TEST(ResultQueueTest, PopTimesOutWhenEmpty) {
  ResultQueue queue;
  EXPECT_FALSE(queue.pop(std::chrono::microseconds(100)).has_value());
}

}  // namespace
}  // namespace ruda
