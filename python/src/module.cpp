// gravcomp._gravcomp: the compiled part of the Python package (python/gravcomp/__init__.py
// re-exports it). The library's exceptions become Python exceptions derived from ValueError.

#include "bindings.hpp"
#define GRAVCOMP_NUMPY_IMPORT
#include "numpy_api.hpp"
#include "gravcomp/batch.hpp"
#include "gravcomp/types.hpp"
#ifdef GRAVCOMP_PYTHON_HAS_URDF
#include "gravcomp/urdf.hpp"
#endif

namespace gravcomp::python {

void bindErrors(nb::module_& m) {
  auto error = nb::exception<gravcomp::Error>(m, "Error", PyExc_ValueError);
  auto model = nb::exception<gravcomp::ModelError>(m, "ModelError", error.ptr());
  nb::exception<gravcomp::ArgumentError>(m, "ArgumentError", error.ptr());
#ifdef GRAVCOMP_PYTHON_HAS_URDF
  nb::exception<gravcomp::UrdfError>(m, "UrdfError", model.ptr());
#else
  (void)model;
#endif
}

}  // namespace gravcomp::python

NB_MODULE(_gravcomp, m) {
  using namespace gravcomp::python;
  if (_import_array() < 0) throw nb::python_error();
  m.doc() = "gravcomp's C++ library: gravity and base-acceleration compensation for serial arms";
#ifdef GRAVCOMP_PYTHON_HAS_URDF
  m.attr("has_urdf") = true;
#else
  m.attr("has_urdf") = false;
#endif
  m.attr("batch_path") = gravcomp::batchPathName(gravcomp::bestBatchPath());
  bindErrors(m);
  bindArm(m);
  bindAnalysis(m);
  bindIdentification(m);
  bindLogs(m);
  bindBenchSupport(m);
}
