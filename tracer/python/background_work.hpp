#pragma once
// Long C++ work (a render, a comparison) run from Python without holding the GIL, with Python's
// progress and cancel callbacks bridged safely.
//
// The work runs on a thread of its own; the calling thread waits for it with the GIL released and
// wakes every few milliseconds to take the GIL back, pass the latest progress fraction to the
// Python callback, look at the cancel object and run Python's signal handlers (so Ctrl-C stops a
// render). Python code therefore only ever runs on the calling thread with the GIL held, and the
// worker never waits for the GIL: no deadlock, and other Python threads run meanwhile.
#include <atomic>
#include <chrono>
#include <functional>
#include <string>

#include <pybind11/pybind11.h>

namespace celray::python {

namespace py = pybind11;

class BackgroundWork {
public:
    // progress: None or a callable taking a float in [0, 1] (called with 0 first and 1 at the end);
    // cancel: None, an object with is_set() (threading.Event) or a callable returning a bool.
    // Raises TypeError for anything else. `what` starts the cancel message ("scene.json: render").
    BackgroundWork(py::object progress, py::object cancel, std::string what);

    // For RenderOptions::cancel and BuildOptions::cancel: true once the cancel object said so.
    const std::atomic<bool>* cancelFlag() const { return &cancelled_; }
    // For RenderOptions::progress (called from worker threads): keeps the latest fraction.
    std::function<void(double)> progressSink();

    // Runs `work` (which must not touch Python objects) to its end. Rethrows what it threw, or what
    // a Python callback raised (then the work is stopped first), or celray::Error("<what>
    // cancelled") when the cancel object turned true before the work was done.
    void run(const std::function<void()>& work);

private:
    void poll();  // with the GIL held
    bool cancelRequested() const;

    py::object progress_, cancel_;
    bool cancelIsEvent_ = false;
    std::string what_;
    std::atomic<bool> cancelled_{false};
    std::atomic<double> fraction_{0.0};
    double reported_ = -1.0;
};

// How often the waiting thread wakes to poll: short enough for a responsive progress bar and
// cancel, long enough to cost nothing next to a render.
constexpr std::chrono::milliseconds kPollInterval{10};

}  // namespace celray::python
