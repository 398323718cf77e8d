#pragma once
// The NumPy C API: making and reading arrays directly costs a tenth of going through DLPack
// (docs/design.md §12). module.cpp imports it once (GRAVCOMP_NUMPY_IMPORT); the other files use it.

#include <nanobind/nanobind.h>  // Python.h first

#define PY_ARRAY_UNIQUE_SYMBOL gravcomp_numpy_api
#ifndef GRAVCOMP_NUMPY_IMPORT
#define NO_IMPORT_ARRAY
#endif
#define NPY_NO_DEPRECATED_API NPY_1_7_API_VERSION
#include <numpy/arrayobject.h>
