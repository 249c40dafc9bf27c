// The parts of the _ruda module, one file each; module.cc puts them together.
#pragma once

#include <pybind11/pybind11.h>

namespace ruda::python {

void bind_engine(pybind11::module_& m);       // engine_binding.cc: ruda.Engine
void bind_descriptors(pybind11::module_& m);  // descriptors_binding.cc: ruda.descriptors
void bind_variants(pybind11::module_& m);     // variants_binding.cc: ruda.variants

}  // namespace ruda::python
