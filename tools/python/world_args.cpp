// pitch Python module: overrides from Python arguments and error translation (world_args.h).
#include "tools/python/world_args.h"

#include "tools/python/bindings.h"

#include <stdexcept>

#include "learning/table_errors.h"
#include "tools/runs/errors.h"
#include "worlds/config_error.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

std::string yaml_of(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v))
    return py::repr(v).cast<std::string>();
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    std::string out = "[";
    bool first = true;
    for (const auto& item : v) {
      if (!first) out += ", ";
      out += yaml_of(item);
      first = false;
    }
    return out + "]";
  }
  throw py::type_error("override value " + py::repr(v).cast<std::string>() +
                       ": expected bool, int, float, str, list or tuple");
}

std::string key_of(std::string key) {
  for (std::size_t i = key.find("__"); i != std::string::npos; i = key.find("__", i + 1))
    key.replace(i, 2, ".");
  return key;
}

}  // namespace

std::vector<std::string> override_assignments(const py::object& overrides,
                                              const py::kwargs& kwargs) {
  std::vector<std::string> out;
  if (!overrides.is_none()) {
    if (!py::isinstance<py::dict>(overrides))
      throw py::type_error("overrides: expected a dict of key.path -> value");
    for (const auto& [k, v] : overrides.cast<py::dict>())
      out.push_back(py::str(k).cast<std::string>() + "=" + yaml_of(v));
  }
  for (const auto& [k, v] : kwargs)
    out.push_back(key_of(py::str(k).cast<std::string>()) + "=" + yaml_of(v));
  return out;
}

worlds::World load_world_args(const std::string& path, const std::vector<std::string>& sets,
                              const std::vector<worlds::Override>& flags) {
  std::vector<worlds::Override> all;
  for (const auto& s : sets) all.push_back(worlds::Override::set(s));
  all.insert(all.end(), flags.begin(), flags.end());
  return worlds::load_world_labelled(path, all);
}

void bind_errors(py::module_& m) {
  static py::exception<worlds::ConfigError> config_error(m, "ConfigError", PyExc_ValueError);
  config_error.doc() =
      "A bad world file, override or run directory; str() is the CLI's one-line message "
      "FILE:LINE:COL: key.path: message.";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const worlds::ConfigError& e) {
      config_error(e.what());
    } catch (const runs::InputError& e) {
      config_error(e.what());
    } catch (const learning::TableFileError& e) {  // a corrupt table or weights file
      config_error(e.what());
    } catch (const std::logic_error& e) {
      if (dynamic_cast<const std::invalid_argument*>(&e) ||
          dynamic_cast<const std::out_of_range*>(&e))
        throw;
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace pitch::python
