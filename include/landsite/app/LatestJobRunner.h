#pragma once
// One worker thread that runs the newest job it was given, for work the render thread must never
// wait for (loading a scene, re-running the analysis while a slider moves). Submitting while a job
// waits replaces it; a job already running finishes, but take() hands out only results newer than
// the last one taken, so the latest request always wins and a slow old one cannot overwrite it.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

namespace landsite::app {

template <class T>
class LatestJobRunner {
public:
    struct Finished {
        std::uint64_t id = 0;   // what submit() returned for it
        std::optional<T> value;  // empty when the job threw
        std::string error;       // what() of the exception it threw
        double seconds = 0;      // how long the job ran
    };

    LatestJobRunner() : worker_([this] { loop(); }) {}
    ~LatestJobRunner() {
        {
            std::lock_guard lock(mutex_);
            stopping_ = true;
        }
        wake_.notify_all();
        worker_.join();  // a running job is let finish: jobs hold no handle to cancel them
    }
    LatestJobRunner(const LatestJobRunner&) = delete;
    LatestJobRunner& operator=(const LatestJobRunner&) = delete;

    // Queues `job`, dropping a queued one that has not started. Returns its id (increasing).
    std::uint64_t submit(std::function<T()> job) {
        std::uint64_t id;
        {
            std::lock_guard lock(mutex_);
            id = ++last_submitted_;
            queued_ = std::move(job);
            queued_id_ = id;
        }
        wake_.notify_one();
        return id;
    }

    // The newest finished result not taken yet, if it is newer than the last one taken.
    std::optional<Finished> take() {
        std::lock_guard lock(mutex_);
        if (!finished_ || finished_->id <= last_taken_) return std::nullopt;
        last_taken_ = finished_->id;
        std::optional<Finished> out = std::move(finished_);
        finished_.reset();
        return out;
    }

    // A job is queued or running.
    bool busy() const {
        std::lock_guard lock(mutex_);
        return queued_ != nullptr || running_id_ != 0;
    }
    // The id of the newest job submitted (0: none yet).
    std::uint64_t lastSubmitted() const {
        std::lock_guard lock(mutex_);
        return last_submitted_;
    }

    // Blocks until no job is queued or running (tests and shutdown paths; never the render loop).
    void waitIdle() {
        std::unique_lock lock(mutex_);
        idle_.wait(lock, [&] { return queued_ == nullptr && running_id_ == 0; });
    }

private:
    void loop() {
        std::unique_lock lock(mutex_);
        for (;;) {
            wake_.wait(lock, [&] { return stopping_ || queued_ != nullptr; });
            if (stopping_) return;
            std::function<T()> job = std::move(queued_);
            queued_ = nullptr;
            running_id_ = queued_id_;
            lock.unlock();

            Finished done;
            done.id = running_id_;
            const auto start = std::chrono::steady_clock::now();
            try {
                done.value.emplace(job());
            } catch (const std::exception& e) {
                done.error = e.what();
            } catch (...) {
                done.error = "unknown error";
            }
            done.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

            lock.lock();
            if (!finished_ || finished_->id < done.id) finished_ = std::move(done);
            running_id_ = 0;
            if (queued_ == nullptr) idle_.notify_all();
        }
    }

    mutable std::mutex mutex_;
    std::condition_variable wake_, idle_;
    std::function<T()> queued_;
    std::uint64_t queued_id_ = 0;
    std::uint64_t running_id_ = 0;
    std::uint64_t last_submitted_ = 0;
    std::uint64_t last_taken_ = 0;
    std::optional<Finished> finished_;
    bool stopping_ = false;
    std::thread worker_;  // last: starts once every member above is built
};

}  // namespace landsite::app
