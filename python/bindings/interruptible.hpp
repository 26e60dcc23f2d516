// Runs C++ work with the GIL released, so a notebook stays responsive and Python threads run
// meanwhile, while Ctrl-C still works: the calling thread wakes every 50 ms, takes the GIL and
// lets Python handle its signals. A KeyboardInterrupt (or any exception a signal handler raises)
// sets `stop`, the work ends its runs in flight as "interrupted" (core/execute/run_executor.hpp),
// and the exception is raised once the work has returned.
#pragma once

#include <atomic>
#include <functional>

namespace ctrlbench::python {

/// \brief Calls work(stop) on a thread of its own and waits for it as described above. Must be
/// called with the GIL held. Rethrows what `work` throws, then a pending Python exception.
void call_interruptibly(const std::function<void(const std::atomic<bool>& stop)>& work);

/// Whether a signal reached a call_interruptibly in flight: a Python controller's update then
/// ends its run (as interrupted) instead of calling Python again.
bool interrupt_requested();

/// Whether a call_interruptibly is running on some thread: the registry is not changed then.
bool work_in_flight();

}  // namespace ctrlbench::python
