#pragma once
// Ends the test program with `why` (and kills process group `group`, when given, the programs the
// test started) if the scope it guards is not left within `limit`: a hang in a driver, a library
// or a started program fails the test at once, with a reason, instead of when ctest gives up.
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

namespace landsite::test {

class Watchdog {
public:
    explicit Watchdog(std::string why, std::chrono::seconds limit = std::chrono::seconds(10), pid_t group = 0)
        : thread_([this, why = std::move(why), limit, group] {
              const auto until = std::chrono::steady_clock::now() + limit;
              while (!done_ && std::chrono::steady_clock::now() < until)
                  std::this_thread::sleep_for(std::chrono::milliseconds(20));
              if (!done_) {
                  std::fprintf(stderr, "%s\n", why.c_str());
                  if (group > 0) kill(-group, SIGKILL);
                  std::_Exit(1);
              }
          }) {}
    ~Watchdog() {
        done_ = true;
        thread_.join();
    }
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

private:
    std::atomic<bool> done_{false};
    std::thread thread_;
};

}  // namespace landsite::test
