// The apps' LCM logs, as gravcomp-log reads them (the library it runs, gravcomp::logs): read_log's
// columns and holds_from_log's holds text. Needs LCM; without it both raise ValueError.

#include <string>
#include <vector>

#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include "bindings.hpp"
#ifdef GRAVCOMP_PYTHON_HAS_LCM
#include "arrays.hpp"
#include "gravcomp/logs/holds.hpp"
#include "gravcomp/logs/log_columns.hpp"
#include "gravcomp/types.hpp"
#endif

namespace gravcomp::python {
namespace {

#ifdef GRAVCOMP_PYTHON_HAS_LCM
// A log's text (a robot or joint name) as str; bytes that are not UTF-8 as surrogate escapes, so
// that nothing is lost and nothing raises.
nb::object text(const std::string& s) {
  return nb::steal(PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "surrogateescape"));
}

nb::object columnValues(const logs::Column& column) {
  switch (column.kind) {
    case logs::CellKind::Integer:
      return nb::cast(toArray(column.integers));
    case logs::CellKind::Real:
      return nb::cast(toArray(column.reals));
    case logs::CellKind::Text:
      break;
  }
  nb::list values;
  for (const std::string& s : column.texts) values.append(text(s));
  return values;
}

// {"channels": {channel: (type, rows, [(column, values)])}, "problems", "truncated_end", "unknown", "events"}
nb::dict readLogOf(const std::string& path) {
  logs::LogColumns log;
  try {
    nb::gil_scoped_release unlocked;
    log = logs::readLogColumns(path);
  } catch (const gravcomp::Error& e) {
    throw gravcomp::Error(std::string("read_log: ") + e.what());
  }
  nb::dict channels;
  for (const auto& [name, table] : log.channels) {
    nb::list columns;
    for (const logs::Column& column : table.columns) columns.append(nb::make_tuple(column.name, columnValues(column)));
    channels[name.c_str()] = nb::make_tuple(table.type, table.rows, columns);
  }
  nb::dict unknown;
  for (const auto& [name, events] : log.unknown) unknown[text(name)] = events;
  nb::dict out;
  out["channels"] = channels;
  out["problems"] = log.problems;
  out["truncated_end"] = log.truncated_end;
  out["unknown"] = unknown;
  out["events"] = log.events;
  return out;
}

// (status, csv, summary) of gravcomp-log holds PATH OPTIONS..., the options parsed as it parses them.
nb::tuple holdsFromLogOf(const std::string& path, const std::vector<std::string>& options) {
  std::string log_path = path;
  const logs::HoldOptions parsed = logs::parseHoldOptions(options, log_path);  // std::invalid_argument: ValueError
  logs::HoldsExtraction result;
  {
    nb::gil_scoped_release unlocked;
    result = logs::extractHoldsText(log_path, parsed);
  }
  return nb::make_tuple(result.status, result.csv, result.summary);
}
#else
[[noreturn]] void noLcm(const char* where) {
  throw nb::value_error((std::string(where) + ": this build of gravcomp has no LCM (liblcm-dev, liblcm-bin and lcm-gen were not "
                                              "found when it was built: install them and reinstall; gravcomp-log reads the same logs)")
                            .c_str());
}
#endif

}  // namespace

void bindLogs(nb::module_& m) {
#ifdef GRAVCOMP_PYTHON_HAS_LCM
  m.attr("has_lcm") = true;
  m.def("_read_log", &readLogOf, nb::arg("path"));
  m.def("_holds_from_log", &holdsFromLogOf, nb::arg("path"), nb::arg("options"));
#else
  m.attr("has_lcm") = false;
  m.def("_read_log", [](nb::args, nb::kwargs) -> nb::object { noLcm("read_log"); });
  m.def("_holds_from_log", [](nb::args, nb::kwargs) -> nb::object { noLcm("holds_from_log"); });
#endif
}

}  // namespace gravcomp::python
