#include "common.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <sstream>

namespace trispace::python {

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

std::string shapeText(const py::array& a) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i) << (a.ndim() == 1 ? "," : "");
  s << ")";
  return s.str();
}

// Numbers only: a string would otherwise become the number it spells ("1.5") and None NaN.
Array asArray(py::handle value, const char* name) {
  if (value.is_none() || py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) ||
      py::isinstance<py::dict>(value))
    throw py::type_error(std::string(name) + ": expected numbers (a list or a numpy array), got " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  if (py::isinstance<py::array>(value)) {
    const char kind = py::reinterpret_borrow<py::array>(value).dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
      throw py::type_error(std::string(name) + ": expected a real numeric array, got dtype " +
                           std::string(py::str(py::reinterpret_borrow<py::array>(value).dtype())));
  }
  Array a = Array::ensure(value);
  if (!a) {
    PyErr_Clear();
    throw py::type_error(std::string(name) + ": expected numbers (a list or a numpy array), got " +
                         std::string(py::str(py::repr(value))).substr(0, 80));
  }
  return a;
}

void checkFinite(const double* v, Eigen::Index size, const char* name) {
  for (Eigen::Index i = 0; i < size; ++i)
    if (!std::isfinite(v[i]))
      throw py::value_error(std::string(name) + "[" + std::to_string(i) + "] is " + std::to_string(v[i]) +
                            "; expected a finite number");
}

Array vectorArray(py::handle value, const char* name, Eigen::Index size) {
  Array a = asArray(value, name);
  if (a.ndim() != 1 || (size >= 0 && a.shape(0) != size))
    throw py::value_error(std::string(name) + ": expected " +
                          (size >= 0 ? std::to_string(size) + " numbers" : std::string("a 1-D array")) +
                          ", got shape " + shapeText(a));
  return a;
}

}  // namespace

VecX toVector(py::handle value, const char* name, Eigen::Index size, bool finite) {
  const Array a = vectorArray(value, name, size);
  VecX v = Eigen::Map<const VecX>(a.data(), a.shape(0));
  if (finite) checkFinite(v.data(), v.size(), name);
  return v;
}

void copyVector(py::handle value, const char* name, VecX& out) {
  const Array a = vectorArray(value, name, out.size());
  std::memcpy(out.data(), a.data(), sizeof(double) * static_cast<size_t>(out.size()));
}

MatX toMatrix(py::handle value, const char* name, Eigen::Index rows, Eigen::Index cols) {
  const Array a = asArray(value, name);
  if (a.ndim() != 2 || (rows >= 0 && a.shape(0) != rows) || (cols >= 0 && a.shape(1) != cols)) {
    const std::string want = "(" + (rows >= 0 ? std::to_string(rows) : std::string("N")) + ", " +
                             (cols >= 0 ? std::to_string(cols) : std::string("M")) + ")";
    throw py::value_error(std::string(name) + ": expected a 2-D array of shape " + want + ", got shape " +
                          shapeText(a));
  }
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  MatX m = Eigen::Map<const RowMajor>(a.data(), a.shape(0), a.shape(1));
  checkFinite(m.data(), m.size(), name);
  return m;
}

double toDouble(py::handle value, const std::string& name) {
  if (py::isinstance<py::bool_>(value) ||
      !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value) || py::hasattr(value, "__float__")) ||
      py::isinstance<py::str>(value))
    throw py::type_error(name + ": expected a number, got " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  return py::float_(py::reinterpret_borrow<py::object>(value)).cast<double>();
}

long long toInteger(py::handle value, const std::string& name) {
  if (py::isinstance<py::bool_>(value) || !py::hasattr(value, "__index__"))
    throw py::type_error(name + ": expected an integer, got " +
                         std::string(py::str(py::type::of(value).attr("__name__"))));
  const py::int_ number(py::reinterpret_borrow<py::object>(value));
  const long long v = PyLong_AsLongLong(number.ptr());
  if (v == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    throw py::value_error(name + ": " + py::repr(number).cast<std::string>() + " is out of range");
  }
  return v;
}

VecX toVectorOr(py::handle value, const char* name, Eigen::Index size, const VecX& fallback) {
  return value.is_none() ? fallback : toVector(value, name, size);
}

py::object fromJson(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& item : value) out.append(fromJson(item));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [key, item] : value.items()) out[py::str(key)] = fromJson(item);
      return out;
    }
    default:
      return py::none();
  }
}

std::string toYaml(py::handle value, const std::string& what) {
  if (value.is_none()) return "null";
  if (py::isinstance<py::bool_>(value) || py::isinstance(value, py::module_::import("numpy").attr("bool_")))
    return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) {
    // JSON's quoting is valid YAML and keeps the text a string whatever it spells.
    return py::module_::import("json").attr("dumps")(value).cast<std::string>();
  }
  if (py::isinstance<py::int_>(value) || py::isinstance(value, py::module_::import("numpy").attr("integer")))
    return std::string(py::str(py::int_(py::reinterpret_borrow<py::object>(value))));
  if (py::isinstance<py::float_>(value) || py::isinstance(value, py::module_::import("numpy").attr("floating"))) {
    const double v = value.cast<double>();
    if (std::isnan(v)) return ".nan";
    if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
    return std::string(py::repr(py::float_(v)));  // the shortest text that reads back as v
  }
  if (py::isinstance<py::dict>(value)) {
    std::string out = "{";
    bool first = true;
    for (auto item : py::reinterpret_borrow<py::dict>(value)) {
      if (!py::isinstance<py::str>(item.first)) throw py::type_error(what + ": keys must be strings");
      out += (first ? "" : ", ") + toYaml(item.first, what) + ": " +
             toYaml(item.second, what + "." + item.first.cast<std::string>());
      first = false;
    }
    return out + "}";
  }
  if (py::isinstance<py::array>(value)) return toYaml(value.attr("tolist")(), what);
  if (py::isinstance<py::sequence>(value)) {
    std::string out = "[";
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    for (size_t i = 0; i < seq.size(); ++i)
      out += (i ? ", " : "") + toYaml(seq[i], what + "[" + std::to_string(i) + "]");
    return out + "]";
  }
  throw py::type_error(what + ": cannot use a value of type " +
                       std::string(py::str(py::type::of(value).attr("__name__"))) +
                       " (expected a number, bool, string, list, numpy array or dict)");
}

bool pathExists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

void raiseFileNotFound(const std::string& message) {
  PyErr_SetString(PyExc_FileNotFoundError, message.c_str());
  throw py::error_already_set();
}

ModelHandle::ModelHandle(std::shared_ptr<const Model> m, std::string source)
    : model(std::move(m)), data(std::make_shared<Data>(*model)), path(std::move(source)) {}

py::object progressCallable(py::handle progress, const std::string& label) {
  if (progress.is_none() || (py::isinstance<py::bool_>(progress) && !progress.cast<bool>())) return py::none();
  if (py::isinstance<py::bool_>(progress)) return py::module_::import("trispace._progress").attr("TextBar")(label);
  if (!PyCallable_Check(progress.ptr()))
    throw py::type_error("progress: expected True, False, None or a callable, got " +
                         std::string(py::str(py::type::of(progress).attr("__name__"))));
  return py::reinterpret_borrow<py::object>(progress);
}

}  // namespace trispace::python
