// Controllers written in Python: a class with configure(context), reset(state) and
// update(state, reference, model) -> torques (docs/python.md), run by the episode loop as any
// controller. Each call takes the GIL; a Python exception in update is reported through
// Controller::Failure with its traceback, one in configure or reset is thrown as a
// std::runtime_error with its traceback.
#pragma once

#include <pybind11/pybind11.h>

#include <string>

namespace mmbench {

// Registers the controller `id` made by calling `cls()` for every run, with the parameter
// section `section` whose fields are the keys of `defaults` (float, int, bool, str or a list of
// floats: the field's type). std::runtime_error when refused (controllers/registry.h).
void RegisterPythonController(const std::string& id, pybind11::object cls,
                              const std::string& section, pybind11::dict defaults,
                              const std::string& help);

// "Traceback (most recent call last): ..." of the Python exception `e`; needs the GIL.
std::string PythonTraceback(pybind11::error_already_set& e);

}  // namespace mmbench
