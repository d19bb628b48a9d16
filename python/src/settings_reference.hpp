#pragma once
// Every plug-in's settings (algorithms/bindings/setting.hpp) as Python data,
// from which the package's docstrings, the stubs of serene._core and
// docs/cli.md's tables are made (scripts/settings_reference.py).
#include <pybind11/pybind11.h>

namespace serene {

namespace py = pybind11;

// {"shared": [entry...], "algorithms": {name: [entry...]}, "tasks": {name: [entry...]}},
// each entry a dict: keyword, flag, section, key, kind, range, choices, default,
// help, symbol, recorded_when_default.
py::dict settings_reference();

}  // namespace serene
