// Background work for the editor: one task at a time on its own std::thread, the newest request
// wins. A request while a task runs asks that task to stop (its progress callback returns false)
// and runs as soon as it has. Results are collected by poll() on the UI thread, which alone
// touches the editor state and OpenGL.
#pragma once
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "core/mesh/mesh.hpp"

namespace cagekit::editor {

using Clock = std::chrono::steady_clock;

inline double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

template <class R>
struct JobOutcome {
  std::optional<R> value;     // set when the task returned
  std::string error;          // one line, when it threw
  bool cancelled = false;     // it stopped because it was asked to
  uint64_t id = 0;            // the request's id
  Clock::time_point requested;  // when request() was called
  double run_ms = 0.0;        // time the task itself ran
};

template <class R>
class LatestJob {
 public:
  // progress(fraction, stage) -> false when the task should stop (throw Cancelled).
  using Progress = std::function<bool(double, const char*)>;
  using Task = std::function<R(const Progress&)>;

  LatestJob() = default;
  LatestJob(const LatestJob&) = delete;
  LatestJob& operator=(const LatestJob&) = delete;
  ~LatestJob() {
    cancel();
    if (thread_.joinable()) thread_.join();
  }

  // Queues `task` (replacing a queued one) and asks a running one to stop. Returns its id.
  uint64_t request(Task task) {
    std::lock_guard<std::mutex> lock(mu_);
    Pending p{std::move(task), ++last_id_, Clock::now()};
    if (!running_) {
      start(std::move(p));  // idle: no need to wait for the next poll
    } else {
      pending_ = std::move(p);
      stop_ = true;
    }
    return last_id_;
  }

  // Drops a queued task and asks a running one to stop.
  void cancel() {
    std::lock_guard<std::mutex> lock(mu_);
    pending_.reset();
    if (running_) stop_ = true;
  }

  // UI thread, once a frame: hands over a finished task's outcome and starts a queued task.
  std::optional<JobOutcome<R>> poll() {
    std::optional<JobOutcome<R>> out;
    std::lock_guard<std::mutex> lock(mu_);
    if (running_ && finished_) {
      thread_.join();
      running_ = false;
      out = std::move(finished_);
      finished_.reset();
    }
    if (!running_ && pending_) start(std::move(*pending_)), pending_.reset();
    return out;
  }

  bool busy() const {
    std::lock_guard<std::mutex> lock(mu_);
    return running_ || pending_.has_value();
  }
  double progress() const { return progress_.load(); }
  std::string stage() const {
    std::lock_guard<std::mutex> lock(mu_);
    return stage_;
  }

 private:
  struct Pending {
    Task task;
    uint64_t id;
    Clock::time_point requested;
  };

  void start(Pending p) {  // mu_ held
    running_ = true;
    stop_ = false;
    progress_ = 0.0;
    stage_ = "starting";
    thread_ = std::thread([this, p = std::move(p)]() {
      JobOutcome<R> o;
      o.id = p.id;
      o.requested = p.requested;
      const auto t0 = Clock::now();
      const Progress progress = [this](double f, const char* stage) {
        progress_ = f;
        {
          std::lock_guard<std::mutex> lock(mu_);
          stage_ = stage ? stage : "";
        }
        return !stop_.load();
      };
      try {
        o.value.emplace(p.task(progress));
      } catch (const Cancelled&) {
        o.cancelled = true;
      } catch (const std::exception& e) {
        o.error = e.what();
      } catch (...) {
        o.error = "unknown error";
      }
      o.run_ms = ms_since(t0);
      std::lock_guard<std::mutex> lock(mu_);
      finished_ = std::move(o);
    });
  }

  mutable std::mutex mu_;
  std::thread thread_;
  bool running_ = false;
  std::optional<Pending> pending_;
  std::optional<JobOutcome<R>> finished_;
  std::atomic<bool> stop_{false};
  std::atomic<double> progress_{0.0};
  std::string stage_;
  uint64_t last_id_ = 0;
};

}  // namespace cagekit::editor
