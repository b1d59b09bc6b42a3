#include "landsite/app/LatestJobRunner.h"

#include <atomic>
#include <future>
#include <stdexcept>

#include <gtest/gtest.h>

namespace landsite::app {
namespace {

TEST(LatestJobRunner, HandsOutAResultOnce) {
    LatestJobRunner<int> runner;
    const auto id = runner.submit([] { return 42; });
    runner.waitIdle();
    auto done = runner.take();
    ASSERT_TRUE(done);
    EXPECT_EQ(done->id, id);
    ASSERT_TRUE(done->value);
    EXPECT_EQ(*done->value, 42);
    EXPECT_TRUE(done->error.empty());
    EXPECT_GE(done->seconds, 0.0);
    EXPECT_FALSE(runner.take());
    EXPECT_FALSE(runner.busy());
}

TEST(LatestJobRunner, AJobThatThrowsGivesItsMessage) {
    LatestJobRunner<int> runner;
    runner.submit([]() -> int { throw std::runtime_error("bad file"); });
    runner.waitIdle();
    auto done = runner.take();
    ASSERT_TRUE(done);
    EXPECT_FALSE(done->value);
    EXPECT_EQ(done->error, "bad file");
}

TEST(LatestJobRunner, TheNewestRequestWinsAndQueuedOnesAreDropped) {
    LatestJobRunner<int> runner;
    std::promise<void> release;
    std::shared_future<void> gate = release.get_future().share();
    std::promise<void> started;
    std::atomic<int> runs{0};
    runner.submit([&, gate] {
        started.set_value();
        gate.wait();
        ++runs;
        return 1;
    });
    started.get_future().wait();  // the first runs now; the next two wait
    runner.submit([&] {
        ++runs;
        return 2;
    });
    const auto last = runner.submit([&] {
        ++runs;
        return 3;
    });
    EXPECT_TRUE(runner.busy());
    EXPECT_EQ(runner.lastSubmitted(), last);
    release.set_value();
    runner.waitIdle();
    EXPECT_EQ(runs.load(), 2);  // the second was replaced before it started
    auto done = runner.take();
    ASSERT_TRUE(done);
    EXPECT_EQ(done->id, last);
    EXPECT_EQ(*done->value, 3);
    EXPECT_FALSE(runner.take());
}

TEST(LatestJobRunner, AnOlderResultNeverFollowsANewerOne) {
    LatestJobRunner<int> runner;
    runner.submit([] { return 1; });
    runner.waitIdle();
    runner.submit([] { return 2; });
    runner.waitIdle();
    // Both finished before anyone took: only the newer one is handed out.
    auto done = runner.take();
    ASSERT_TRUE(done);
    EXPECT_EQ(*done->value, 2);
    EXPECT_FALSE(runner.take());
}

TEST(LatestJobRunner, DestroyingItWaitsForTheRunningJob) {
    std::atomic<bool> finished{false};
    {
        LatestJobRunner<int> runner;
        std::promise<void> started;
        runner.submit([&] {
            started.set_value();
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
            finished = true;
            return 0;
        });
        started.get_future().wait();
    }
    EXPECT_TRUE(finished.load());
}

}  // namespace
}  // namespace landsite::app
