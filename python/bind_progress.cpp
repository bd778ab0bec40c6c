// Progress and cancellation from Python (kernel/core/progress.h).
//
// Ctrl-C: at import, the importing (main) thread gets a listener that runs Python's signal
// handlers (PyErr_CheckSignals) every kProgressPollSeconds from the checkpoints of any long
// operation, GIL held or released. A KeyboardInterrupt they raise is kept, the operation is
// cancelled (Cancelled unwinds the C++ code, nothing half-written), and the translator below
// raises the kept KeyboardInterrupt. gestalt.progress(callback) adds a listener for a `with`
// block: callback(stage, fraction), or a tqdm-like bar (update(n) in percent, set_description);
// a callback returning False cancels (gestalt.Cancelled), one raising cancels with its exception.
#include <memory>
#include <string>

#include "kernel/core/progress.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

PyObject* gCancelledType = nullptr;

// The Python exception that cancelled the running operation, raised again by the translator.
struct Kept {
  PyObject* type = nullptr;
  PyObject* value = nullptr;
  PyObject* traceback = nullptr;
} gKept;

// Takes the pending Python exception (GIL held) as the one to raise.
void KeepPythonError() {
  Py_XDECREF(gKept.type);
  Py_XDECREF(gKept.value);
  Py_XDECREF(gKept.traceback);
  PyErr_Fetch(&gKept.type, &gKept.value, &gKept.traceback);
}

// Runs Python's signal handlers; true (the exception kept) when one raised.
bool PollSignals() {
  if (!Py_IsInitialized()) return false;
  py::gil_scoped_acquire gil;
  if (PyErr_CheckSignals() == 0) return false;
  KeepPythonError();
  return true;
}

class Progress {
 public:
  Progress(py::object target, double interval) : target_(std::move(target)), interval_(interval) {
    if (!(interval_ >= 0.0)) throw InvalidInput("progress: interval must be >= 0 seconds");
    bar_ = py::hasattr(target_, "update");
    if (!bar_ && !PyCallable_Check(target_.ptr())) {
      throw InvalidInput("progress: give a callable f(stage, fraction) or a tqdm-like object with update(n)");
    }
  }

  Progress& Enter() {
    if (scope_) throw InvalidInput("progress: this object is already in use (one `with` at a time)");
    stop_ = false;
    scope_ = std::make_unique<ProgressScope>(ProgressListener{
        .report = [this](std::string_view stage, double fraction) { Report(stage, fraction); },
        .cancel = [this] { return stop_ || PollSignals(); },
        .reportSeconds = interval_});
    return *this;
  }

  const py::object& Target() const { return target_; }

  void Exit() {
    scope_.reset();
    if (bar_ && last_ >= 0) Update(100);
  }

 private:
  void Report(std::string_view stage, double fraction) {
    py::gil_scoped_acquire gil;
    try {
      if (!bar_) {
        const py::object r = target_(std::string(stage), fraction);
        if (r.is(py::bool_(false))) stop_ = true;
        return;
      }
      if (stage != stage_) {
        stage_ = std::string(stage);
        if (py::hasattr(target_, "reset")) target_.attr("reset")(py::arg("total") = 100);
        if (py::hasattr(target_, "set_description")) target_.attr("set_description")(stage_);
        last_ = 0;
      }
      Update(static_cast<int>(fraction * 100.0));
    } catch (py::error_already_set& e) {
      e.restore();
      KeepPythonError();
      stop_ = true;
    }
  }

  void Update(int percent) {
    if (percent > last_) target_.attr("update")(percent - last_);
    last_ = percent;
  }

  py::object target_;
  double interval_;
  bool bar_ = false;
  bool stop_ = false;
  std::string stage_;
  int last_ = -1;
  std::unique_ptr<ProgressScope> scope_;
};

}  // namespace

void BindProgress(py::module_& m, py::handle errorType) {
  gCancelledType = PyErr_NewExceptionWithDoc(
      "gestalt.Cancelled",
      "A long operation stopped by a gestalt.progress callback that returned False (C++\n"
      "gestalt::Cancelled). Ctrl-C raises KeyboardInterrupt instead; either way nothing is half-written.",
      errorType.ptr(), nullptr);
  if (gCancelledType == nullptr) throw py::error_already_set();
  m.add_object("Cancelled", py::handle(gCancelledType));
  // Tried before the other translators (pybind11 runs the last registered first).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Cancelled& e) {
      ClearCancel();
      if (gKept.type != nullptr) {
        PyErr_Restore(gKept.type, gKept.value, gKept.traceback);
        gKept = {};
      } else {
        PyErr_SetString(gCancelledType, e.what());
      }
    }
  });
  static ProgressScope* interrupts = new ProgressScope({.report = nullptr, .cancel = PollSignals});  // the importing thread's
  (void)interrupts;

  py::class_<Progress>(m, "progress",
                       "with gestalt.progress(f): long operations in the block report f(stage, fraction)\n"
                       "(stage a name such as 'csg' or 'hidden lines', fraction 0..1) at most every\n"
                       "`interval` seconds; f returning False cancels (gestalt.Cancelled), f raising\n"
                       "cancels with its exception. A tqdm-like object (with update(n)) gets percent\n"
                       "updates and the stage as its description. Ctrl-C cancels with or without it.")
      .def(py::init<py::object, double>(), py::arg("callback"), py::arg("interval") = 0.1)
      .def("__enter__", &Progress::Enter, py::return_value_policy::reference_internal)
      .def("__exit__", [](Progress& p, py::args) { p.Exit(); return false; })
      .def("__repr__", [](const Progress& p) { return "gestalt.progress(" + py::repr(p.Target()).cast<std::string>() + ")"; });
}

}  // namespace gestalt::python
