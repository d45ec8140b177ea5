#pragma once
// The project's errors as Python exceptions, with the CLI's one-line messages: InputError
// (bad input) as ValueError, IoError (a file that cannot be read or written) as OSError.

#include <pybind11/pybind11.h>

#include "util/errors.h"

namespace game::python {

inline void register_error_translators() {
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
}

}  // namespace game::python
