#include "tracer/python/background_work.hpp"

#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include <celray/error.hpp>

namespace celray::python {

BackgroundWork::BackgroundWork(py::object progress, py::object cancel, std::string what)
    : progress_(std::move(progress)), cancel_(std::move(cancel)), what_(std::move(what)) {
    if (!progress_.is_none() && !PyCallable_Check(progress_.ptr()))
        throw py::type_error(what_ + ": progress: expected None or a callable taking the fraction done");
    if (!cancel_.is_none()) {
        cancelIsEvent_ = py::hasattr(cancel_, "is_set");
        if (!cancelIsEvent_ && !PyCallable_Check(cancel_.ptr()))
            throw py::type_error(what_ + ": cancel: expected None, an object with is_set() (threading.Event) or a callable returning bool");
    }
}

std::function<void(double)> BackgroundWork::progressSink() {
    return [this](double fraction) { fraction_.store(fraction, std::memory_order_relaxed); };
}

bool BackgroundWork::cancelRequested() const {
    if (cancel_.is_none()) return false;
    const py::object answer = cancelIsEvent_ ? cancel_.attr("is_set")() : cancel_();
    return answer.cast<bool>();
}

void BackgroundWork::poll() {
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // KeyboardInterrupt and the like
    const double fraction = fraction_.load(std::memory_order_relaxed);
    if (!progress_.is_none() && fraction != reported_) {
        reported_ = fraction;
        progress_(fraction);
    }
    // After the progress call, so that a callback that sets the cancel object is heard at once.
    if (!cancelled_ && cancelRequested()) cancelled_ = true;
}

void BackgroundWork::run(const std::function<void()>& work) {
    poll();  // progress(0), and a cancel object already set stops the work before it starts
    if (cancelled_) throw Error(what_ + " cancelled");

    struct State {
        std::mutex mutex;
        std::condition_variable finished;
        bool done = false;
        std::exception_ptr error;
    };
    State state;
    std::thread worker([&] {
        try {
            work();
        } catch (...) {
            state.error = std::current_exception();
        }
        {
            std::lock_guard<std::mutex> lock(state.mutex);
            state.done = true;
        }
        state.finished.notify_all();
    });
    std::exception_ptr pythonError;
    for (;;) {
        bool done = false;
        {
            py::gil_scoped_release release;
            std::unique_lock<std::mutex> lock(state.mutex);
            done = state.finished.wait_for(lock, kPollInterval, [&] { return state.done; });
        }
        if (done) break;
        try {
            poll();
        } catch (...) {
            // A callback raised (or Ctrl-C): stop the work, then raise what Python raised.
            pythonError = std::current_exception();
            cancelled_ = true;
            break;
        }
    }
    {
        py::gil_scoped_release release;
        worker.join();
    }
    if (pythonError) std::rethrow_exception(pythonError);
    if (cancelled_) throw Error(what_ + " cancelled");
    if (state.error) std::rethrow_exception(state.error);
    if (!progress_.is_none()) progress_(1.0);
}

}  // namespace celray::python
