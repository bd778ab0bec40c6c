// The Python module `gestalt`: the modelling API for scripts (DESIGN.md, python/).
//
// The module defines the exception classes and calls one binder per area. Every C++ error
// arrives in Python as the matching gestalt exception with the same message.
#include <exception>
#include <string>

#include <cerrno>

#include "io/file_error.h"
#include "kernel/core/error.h"
#include "python/common.h"

namespace gestalt::python {
namespace {

// Exception classes, created once at import and owned by the module for its lifetime.
PyObject* gErrorType = nullptr;
PyObject* gInvalidInputType = nullptr;
PyObject* gParseErrorType = nullptr;
PyObject* gGeometryErrorType = nullptr;
PyObject* gFileErrorType = nullptr;
PyObject* gFileNotFoundType = nullptr;

PyObject* MakeException(py::module_& m, const char* name, const char* doc, py::handle bases) {
  const std::string qualified = std::string("gestalt.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (type == nullptr) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module takes its own reference
  return type;
}

py::object ZeroAsNone(std::uint64_t v) { return v == 0 ? py::none() : py::object(py::int_(v)); }

void RaiseParseError(const ParseError& e) {
  py::object error = py::reinterpret_borrow<py::object>(gParseErrorType)(e.what());
  const FileLocation& at = e.where();
  error.attr("file") = at.file;
  error.attr("line") = ZeroAsNone(at.line);
  error.attr("column") = ZeroAsNone(at.column);
  error.attr("byte_offset") = at.hasByteOffset ? py::object(py::int_(at.byteOffset)) : py::none();
  error.attr("message") = e.message();
  PyErr_SetObject(gParseErrorType, error.ptr());
}

// An OSError as Python's own: OSError(errno, reason, filename), so str(e) reads
// "[Errno 2] No such file or directory: 'part.stl'".
void RaiseFileError(const FileError& e) {
  PyObject* type = e.errorNumber() == ENOENT ? gFileNotFoundType : gFileErrorType;
  py::object error = py::reinterpret_borrow<py::object>(type)(e.errorNumber(), e.reason(), e.path());
  PyErr_SetObject(type, error.ptr());
}

}  // namespace

void BindErrors(py::module_& m) {
  gErrorType = MakeException(m, "Error",
      "Base class of all gestalt errors (C++ gestalt::Error). str(e) is one complete line.",
      PyExc_Exception);
  // InvalidInput also derives from ValueError: a bad argument is what Python code expects to
  // catch as ValueError, and `except gestalt.Error` still catches it.
  gInvalidInputType = MakeException(m, "InvalidInput",
      "Bad parameters given to a function: says which parameter and why (C++ "
      "gestalt::InvalidInput). Derives from gestalt.Error and ValueError.",
      py::make_tuple(py::handle(gErrorType), py::handle(PyExc_ValueError)));
  gParseErrorType = MakeException(m, "ParseError",
      "A file that cannot be read (C++ gestalt::ParseError). str(e) starts with the file name and "
      "the place; the attributes file, line, column, byte_offset (None when not known) and "
      "message (without the place) give the parts.",
      py::handle(gErrorType));
  gGeometryErrorType = MakeException(m, "GeometryError",
      "An operation that cannot produce a valid result, with the reason (C++ gestalt::GeometryError).",
      py::handle(gErrorType));

  gFileErrorType = MakeException(m, "FileError",
      "A file that cannot be opened, read or written (C++ gestalt::FileError): also an OSError, with\n"
      "errno, strerror (why: missing, a folder, no permission, a missing folder) and filename.",
      py::make_tuple(py::handle(gErrorType), py::handle(PyExc_OSError)));
  gFileNotFoundType = MakeException(m, "FileMissingError",
      "A file that does not exist: a gestalt.FileError and a FileNotFoundError (the built-in one).",
      py::make_tuple(py::handle(gFileErrorType), py::handle(PyExc_FileNotFoundError)));

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const FileError& e) {
      RaiseFileError(e);
    } catch (const ParseError& e) {
      RaiseParseError(e);
    } catch (const InvalidInput& e) {
      PyErr_SetString(gInvalidInputType, e.what());
    } catch (const GeometryError& e) {
      PyErr_SetString(gGeometryErrorType, e.what());
    } catch (const Error& e) {
      PyErr_SetString(gErrorType, e.what());
    }
  });
}

py::handle ErrorType() { return gErrorType; }

double RadiusOrDiameter(std::optional<double> r, std::optional<double> d, const std::string& what,
                        std::optional<double> fallback) {
  if (r && d) throw InvalidInput(what + ": give the radius or the diameter, not both");
  if (d) return *d / 2;
  if (r) return *r;
  if (fallback) return *fallback;
  throw InvalidInput(what + ": give the radius or the diameter");
}

std::string Repr(double d) { return std::string(py::repr(py::float_(d))); }

py::array_t<double> ToNumpy(const Vec3& v) {
  py::array_t<double> a(3);
  auto w = a.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < 3; ++i) w(i) = v[i];
  return a;
}

void BindScene(py::module_& m);  // python/bind_scene.cpp
void BindCsg(py::module_& m);    // python/bind_csg.cpp
void BindCurve(py::module_& m);    // python/bind_curve.cpp
void BindSurface(py::module_& m);  // python/bind_surface.cpp (after BindCurve: uses its classes)
void BindCubic(py::module_& m);    // python/bind_cubic.cpp (after BindSurface: returns BezierSurface)
void BindProcedural(py::module_& m);  // python/bind_procedural.cpp
void BindParticles(py::module_& m);   // python/bind_particles.cpp
void BindSimplify(py::module_& m);    // python/bind_simplify.cpp (adds Mesh.simplified)
void BindGrammars(py::module_& m);    // python/bind_grammars.cpp (after BindProcedural: returns TurtlePath)
void BindVolume(py::module_& m);   // python/bind_volume.cpp (after BindCsg: takes Solid)
void BindCompose(py::module_& m);  // python/bind_compose.cpp (after all classes: adds to them)
void BindPickle(py::module_& m);   // python/bind_pickle.cpp (likewise)
void BindDisplay(py::module_& m);  // python/bind_display.cpp (likewise)
void BindRepr(py::module_& m);     // python/bind_repr.cpp (likewise)
void BindProgress(py::module_& m, py::handle errorType);  // python/bind_progress.cpp
py::handle ErrorType();
}  // namespace gestalt::python

PYBIND11_MODULE(gestalt, m) {
  using namespace gestalt::python;
  m.doc() =
      "gestalt: a CAD kernel for scripts.\n\n"
      "Exact shapes are tessellated once, at an explicit Tolerance; meshes are gestalt.Mesh, whose\n"
      "positions and triangles are numpy views of the C++ arrays (no copies). C++ errors arrive as\n"
      "gestalt.Error and its subclasses InvalidInput (also a ValueError), ParseError and\n"
      "GeometryError, with the C++ message.";
  m.attr("__version__") = "0.1.0";
  BindErrors(m);
  BindProgress(m, ErrorType());
  BindCore(m);
  BindMesh(m);
  BindPrimitives(m);
  BindAnalysis(m);
  BindIo(m);
  BindRender(m);
  BindScene(m);
  BindCsg(m);
  BindCurve(m);
  BindSurface(m);
  BindCubic(m);
  BindProcedural(m);
  BindParticles(m);
  BindGrammars(m);
  BindSimplify(m);
  BindVolume(m);
  BindCompose(m);
  BindPickle(m);
  BindDisplay(m);
  BindRepr(m);
}
