#include "python/bindings/interruptible.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include <pybind11/pybind11.h>

namespace py = pybind11;

namespace ctrlbench::python {

namespace {

std::atomic<int> g_work_in_flight{0};
std::atomic<bool> g_interrupt_requested{false};

/// Counts a call in flight for as long as it lives.
struct InFlight {
  InFlight() { ++g_work_in_flight; }
  ~InFlight() { --g_work_in_flight; }
  InFlight(const InFlight&) = delete;
  InFlight& operator=(const InFlight&) = delete;
};

}  // namespace

bool work_in_flight() { return g_work_in_flight.load() > 0; }

bool interrupt_requested() { return g_interrupt_requested.load(std::memory_order_relaxed); }

void call_interruptibly(const std::function<void(const std::atomic<bool>& stop)>& work) {
  const InFlight in_flight;
  g_interrupt_requested = false;
  std::atomic<bool> stop{false};
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  // The exception a signal handler raised, fetched while the GIL was held and restored after.
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* traceback = nullptr;
  {
    const py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        work(stop);
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      done = true;
      finished.notify_one();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      lock.unlock();
      {
        const py::gil_scoped_acquire acquire;
        if (type == nullptr && PyErr_CheckSignals() != 0) {
          PyErr_Fetch(&type, &value, &traceback);
          stop = true;
          g_interrupt_requested = true;
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (type != nullptr) {
    PyErr_Restore(type, value, traceback);
    throw py::error_already_set();
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ctrlbench::python
