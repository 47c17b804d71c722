// hocbf.System and hocbf.Barrier: an expression system and an expression
// barrier (docs/extending.md, "Your own system") made in Python, from strings
// or from sympy expressions, with no file. Each is the scenario's own
// `model: {type: expression, ...}` or `barriers: [{type: expression, ...}]`
// entry as a value (to_dict()); Scenario.from_dict takes the objects
// themselves wherever that entry goes. A sympy expression is printed to the
// engine's grammar (expression/parser.hpp) by SympyPrinter below: what the
// grammar cannot say is refused, never approximated by another function.
#include <pybind11/stl.h>

#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bindings.hpp"
#include "constructed_only.hpp"
#include "hocbf/errors.hpp"
#include "hocbf/expression/expression_limits.hpp"
#include "hocbf/expression/parser.hpp"
#include "hocbf/model/expression_system_model.hpp"
#include "hocbf/sim/scenario_loading.hpp"

namespace hocbf::python {

/// One state or input of a System: the scenario's {name, unit, description}.
struct Variable {
  std::string name, unit, description;
};

/// hocbf.System: the texts of a model: {type: expression, ...} entry.
struct ExpressionSystemObject {
  std::vector<Variable> states, inputs;
  std::vector<std::pair<std::string, double>> parameters;  // in the order given
  std::vector<std::string> f;
  std::vector<std::vector<std::string>> g;
  std::vector<std::string> position;  // empty, or [X, Y]
  std::optional<std::string> speed;
};

/// hocbf.Barrier: the texts of a barriers: [{type: expression, ...}] entry.
struct ExpressionBarrierObject {
  std::string h;
  std::vector<std::pair<std::string, double>> parameters;
};

}  // namespace hocbf::python

HOCBF_PYTHON_CONSTRUCTED_ONLY(hocbf::python::ExpressionSystemObject,
                              "hocbf.System(states=..., inputs=..., f=..., g=...)");
HOCBF_PYTHON_CONSTRUCTED_ONLY(hocbf::python::ExpressionBarrierObject, "hocbf.Barrier(h=...)");

namespace hocbf::python {
namespace {

// sympy when it can be imported (python3-sympy), else None. Imported on
// first use only: a caller of strings never pays for it.
py::object sympy_module() {
  // Leaked on purpose: a static py::object would be released after the
  // interpreter has finalised, at the process's exit (a crash).
  static py::object* module = nullptr;
  if (module == nullptr) {
    try {
      module = new py::object(py::module_::import("sympy"));
    } catch (const py::error_already_set& e) {
      if (!e.matches(PyExc_ImportError)) throw;
      module = new py::object(py::none());
    }
  }
  return *module;
}

// A sympy expression, relation, set or matrix (a Matrix is no Basic): what
// the printer takes or refuses with its own message.
bool is_sympy_object(const py::handle& value) {
  const py::object sympy = sympy_module();
  return !sympy.is_none() && (py::isinstance(value, sympy.attr("Basic")) ||
                              py::isinstance(value, sympy.attr("matrices").attr("MatrixBase")));
}

bool flag(const py::handle& object, const char* name) {
  // sympy's fuzzy flags: True, False or None (and absent on a Matrix)
  return py::getattr(object, name, py::none()).ptr() == Py_True;
}

// A double as the grammar's number: the shortest text that reads back as it
// (Python's repr: 0.1, 1e-08, 1.5e+20); NaN and infinities have no text.
std::string number_text(double v, const std::string& where) {
  if (!std::isfinite(v)) {
    throw py::value_error(where + ": " + (std::isnan(v) ? std::string("NaN") : "an infinity") +
                          " is not a number of the expression language (finite numbers only)");
  }
  return py::repr(py::float_(v));
}

// sympy -> the engine's grammar (expression/parser.hpp):
//   sum := term (("+" | "-") term)*, term := signed (("*" | "/") signed)*,
//   signed := "-" signed | power, power := primary ("^" signed)?
// Each printed piece carries the loosest rule it parses as, so that its user
// wraps it in parentheses exactly where the grammar would group it otherwise.
// The forms follow sympy's own str() (sympy.printing.str.StrPrinter: the
// order of terms and factors, x/(y*z), 1/x, sqrt(x)), so that the text a user
// would write after reading str(expr) gives the same doubles.
class SympyPrinter {
 public:
  enum Level { kSum, kTerm, kSigned, kPower, kAtom };
  struct Printed {
    std::string text;
    Level level;
  };

  SympyPrinter(py::object sympy, std::string where)
      : sympy_(std::move(sympy)), where_(std::move(where)) {}

  std::string print(const py::handle& e) {
    if (!py::isinstance(e, sympy_.attr("Expr"))) {
      throw py::type_error(where_ + ": a sympy " + type_name(e) +
                           " is not a scalar expression (an Expr: no relations, booleans, "
                           "matrices or sets)");
    }
    return node(e).text;
  }

 private:
  // How deep a sympy tree may nest: far beyond the grammar's own limit
  // (expression_limits.hpp, checked when the text is parsed), low enough for
  // the C++ stack.
  static constexpr int kMaxDepth = 4 * expression::kMaxNestingDepth;

  [[noreturn]] void refuse(const std::string& what) const {
    throw py::value_error(where_ + ": " + what);
  }

  std::string wrapped(const py::handle& e, Level at_least) {
    Printed p = node(e);
    return p.level >= at_least ? p.text : "(" + p.text + ")";
  }

  Printed node(const py::handle& e) {
    if (++depth_ > kMaxDepth) {
      refuse("the sympy expression nests deeper than " + std::to_string(kMaxDepth) + " levels");
    }
    Printed out = dispatch(e);
    --depth_;
    return out;
  }

  Printed dispatch(const py::handle& e) {
    const py::object S = sympy_.attr("S");
    if (flag(e, "is_Symbol")) return symbol(e);
    if (e.is(S.attr("Pi"))) return {"pi", kAtom};
    if (e.is(S.attr("Exp1"))) return {"exp(1)", kAtom};
    if (flag(e, "is_Integer")) return integer(e);
    if (flag(e, "is_Rational")) {
      const Printed p = integer(e.attr("p")), q = integer(e.attr("q"));
      return {p.text + "/" + q.text, kTerm};  // (-1)/3 and -(1/3) are the same double
    }
    if (flag(e, "is_Float")) {
      const std::string text = number_text(e.cast<double>(), where_);
      return {text, text[0] == '-' ? kSigned : kAtom};
    }
    if (flag(e, "is_NumberSymbol")) {  // GoldenRatio, EulerGamma, Catalan: their double
      const std::string text = number_text(e.cast<double>(), where_);
      return {text, kAtom};
    }
    if (flag(e, "is_Add")) return sum(e);
    if (flag(e, "is_Mul")) return product(e);
    if (flag(e, "is_Pow")) return power(e);
    if (flag(e, "is_Function")) return function(e);
    const std::string kind = type_name(e);
    if (kind == "ImaginaryUnit") refuse("the imaginary unit I (the expressions are real)");
    if (kind == "Infinity" || kind == "NegativeInfinity" || kind == "ComplexInfinity" ||
        kind == "NaN") {
      refuse("sympy's " + kind + " is not a finite number");
    }
    refuse("a sympy " + kind + " (" + std::string(py::str(e)) +
           ") has no form in the expression language (numbers, names, + - * / ^ and the "
           "functions " +
           function_names() + ")");
  }

  static std::string function_names() {
    std::string out;
    for (const auto& f : expression::functions())
      out += (out.empty() ? "" : ", ") + std::string(f.name);
    return out;
  }

  Printed symbol(const py::handle& e) const {
    const std::string name = py::str(e.attr("name"));
    bool ok = !name.empty() && !(name[0] >= '0' && name[0] <= '9');
    for (const char c : name) {
      ok = ok &&
           ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_');
    }
    if (name == "pi") {
      // The grammar reads pi as the constant: a free symbol of that name
      // would silently become 3.14159...
      refuse(
          "the sympy symbol 'pi' would be read as the constant pi (write sympy.pi for the "
          "constant, or give the symbol another name)");
    }
    if (!ok) {
      refuse("the sympy symbol '" + name +
             "' is not a name of the expression language (ASCII letters, digits and _, not "
             "starting with a digit)");
    }
    return {name, kAtom};
  }

  Printed integer(const py::handle& e) const {
    const auto value = py::reinterpret_steal<py::object>(PyNumber_Long(e.ptr()));
    if (!value) throw py::error_already_set();
    const std::string text = py::str(value);
    // The grammar reads the digits as the nearest double: refuse what has none.
    const double v = PyLong_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      refuse("the integer " + text.substr(0, 20) + "... is too large for a double");
    }
    return {text, text[0] == '-' ? kSigned : kAtom};
  }

  Printed sum(const py::handle& e) {
    const py::list terms = e.attr("as_ordered_terms")();
    std::string text;
    bool first = true;
    for (const auto& term : terms) {
      if (first) {
        text = wrapped(term, kTerm);
      } else if (term.attr("could_extract_minus_sign")().cast<bool>()) {
        text += " - " + wrapped(term.attr("__neg__")(), kTerm);
      } else {
        text += " + " + wrapped(term, kTerm);
      }
      first = false;
    }
    return {text, kSum};
  }

  // As StrPrinter._print_Mul: the sign, then the factors with a negative
  // rational exponent (and a rational's denominator) after one "/".
  Printed product(const py::handle& original) {
    py::object e = py::reinterpret_borrow<py::object>(original);
    const py::tuple split = e.attr("as_coeff_Mul")();
    bool negative = false;
    if (flag(split[0], "is_negative")) {
      negative = true;
      e = e.attr("__neg__")();
    }
    const py::object Mul = sympy_.attr("Mul");
    const py::list factors = py::isinstance(e, Mul) ? py::list(e.attr("as_ordered_factors")())
                                                    : py::list(py::make_tuple(e));
    std::vector<py::object> numerator, denominator;
    for (const auto& item : factors) {
      if (flag(item, "is_commutative") && flag(item, "is_Pow") &&
          flag(item.attr("exp"), "is_Rational") && flag(item.attr("exp"), "is_negative")) {
        denominator.push_back(
            sympy_.attr("Pow")(item.attr("base"), item.attr("exp").attr("__neg__")()));
      } else if (flag(item, "is_Rational") && !flag(item, "is_infinite")) {
        const py::object one = py::int_(1);
        const py::object p = item.attr("p"), q = item.attr("q");
        if (!p.equal(one)) numerator.push_back(sympy_.attr("Integer")(p));
        if (!q.equal(one)) denominator.push_back(sympy_.attr("Integer")(q));
      } else {
        numerator.push_back(py::reinterpret_borrow<py::object>(item));
      }
    }
    std::string text;
    Level level = kTerm;
    if (numerator.empty()) {
      text = "1";
      level = kAtom;
    } else if (numerator.size() == 1) {
      const Printed p = node(numerator[0]);
      text = p.level >= kPower ? p.text : "(" + p.text + ")";
      level = p.level >= kPower ? p.level : kAtom;
    } else {
      for (std::size_t i = 0; i < numerator.size(); ++i) {
        text += (i == 0 ? "" : "*") + wrapped(numerator[i], kPower);
      }
    }
    if (!denominator.empty()) {
      std::string under;
      for (std::size_t i = 0; i < denominator.size(); ++i) {
        under += (i == 0 ? "" : "*") + wrapped(denominator[i], kPower);
      }
      text += "/" + (denominator.size() == 1 ? under : "(" + under + ")");
      level = kTerm;
    }
    if (negative) {
      text = "-" + text;
      if (level > kSigned) level = kSigned;  // -x, -x^2 = -(x^2); -2*x stays a term
    }
    return {text, level};
  }

  Printed power(const py::handle& e) {
    const py::object S = sympy_.attr("S");
    const py::object base = e.attr("base"), exponent = e.attr("exp");
    if (exponent.equal(S.attr("Half"))) return {"sqrt(" + node(base).text + ")", kAtom};
    if (exponent.equal(S.attr("Half").attr("__neg__")())) {
      return {"1/sqrt(" + node(base).text + ")", kTerm};
    }
    if (exponent.equal(S.attr("NegativeOne"))) return {"1/" + wrapped(base, kPower), kTerm};
    if (base.is(S.attr("Exp1"))) return {"exp(" + node(exponent).text + ")", kAtom};
    return {wrapped(base, kAtom) + "^" + wrapped(exponent, kAtom), kPower};
  }

  Printed call(const std::string& name, const py::tuple& args) {
    std::string text = name + "(";
    for (std::size_t i = 0; i < args.size(); ++i) {
      text += (i == 0 ? "" : ", ") + node(args[i]).text;
    }
    return {text + ")", kAtom};
  }

  Printed function(const py::handle& e) {
    if (py::isinstance(e, sympy_.attr("core").attr("function").attr("AppliedUndef"))) {
      refuse("the undefined sympy function " + std::string(py::str(e)) +
             " (write its expression, or make it a parameter)");
    }
    const std::string kind = py::str(e.get_type().attr("__name__"));
    const py::tuple args = e.attr("args");
    static const char* const kSame[] = {"sin",  "cos",  "tan",  "asin", "acos", "atan",
                                        "sinh", "cosh", "tanh", "exp",  "log"};
    for (const char* name : kSame) {
      if (kind == name && args.size() == 1) return call(name, args);
    }
    if (kind == "atan2" && args.size() == 2) return call("atan2", args);
    if (kind == "Abs" && args.size() == 1) return call("abs", args);
    if ((kind == "Min" || kind == "Max") && args.size() >= 2) {
      // min(min(a, b), c): the grammar's min and max take two arguments.
      const std::string name = kind == "Min" ? "min" : "max";
      std::string text = node(args[0]).text;
      for (std::size_t i = 1; i < args.size(); ++i) {
        text = name + "(" + text + ", " + node(args[i]).text + ")";
      }
      return {text, kAtom};
    }
    // The reciprocal functions are one division from the grammar's own.
    static const char* const kReciprocal[][2] = {{"sec", "cos"}, {"csc", "sin"}, {"cot", "tan"}};
    for (const auto& r : kReciprocal) {
      if (kind == r[0] && args.size() == 1) return {"1/" + call(r[1], args).text, kTerm};
    }
    refuse("the sympy function " + kind + " is not in the expression language (" +
           function_names() + "; sec, csc and cot are written as 1/cos, 1/sin and 1/tan)");
  }

  py::object sympy_;
  std::string where_;
  int depth_ = 0;
};

// An expression argument as text: a str as written, a Python number as its
// shortest text, a sympy expression printed (SympyPrinter). WHERE names the
// argument in messages ("f[2]", "h").
std::string expression_text(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::str>(value)) {
    std::string text = text_without_nul(value, where);
    if (text.empty()) throw py::value_error(where + ": an empty expression");
    return text;
  }
  if (PyBool_Check(value.ptr())) {
    throw py::type_error(where + ": a bool is not an expression");
  }
  if (PyLong_Check(value.ptr())) {
    const double v = PyLong_AsDouble(value.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      throw py::value_error(where + ": the integer is too large for a double");
    }
    // The int's own digits: a subclass's __str__ could say anything.
    const auto exact = py::reinterpret_steal<py::object>(PyNumber_Long(value.ptr()));
    if (!exact) throw py::error_already_set();
    return py::str(exact);
  }
  if (PyFloat_Check(value.ptr())) return number_text(PyFloat_AS_DOUBLE(value.ptr()), where);
  if (is_sympy_object(value)) return SympyPrinter(sympy_module(), where).print(value);
  throw py::type_error(
      where + ": a " + type_name(value) + " is not an expression (a str, a number" +
      (sympy_module().is_none()
           ? std::string(", or a sympy expression once python3-sympy is installed)")
           : std::string(" or a sympy expression)")));
}

// A sympy Matrix or a numpy array as its nested lists (f as a column, g as a
// matrix); anything else as it is.
py::object as_nested(const py::handle& value) {
  const py::object sympy = sympy_module();
  const bool matrix =
      !sympy.is_none() && py::isinstance(value, sympy.attr("matrices").attr("MatrixBase"));
  if (matrix || py::isinstance(value, py::module_::import("numpy").attr("ndarray"))) {
    return value.attr("tolist")();
  }
  return py::reinterpret_borrow<py::object>(value);
}

// VALUE's items, for a list argument (a list, tuple, sympy Matrix or numpy
// array): TypeError for a str, bytes, a dict or what is no sequence.
std::vector<py::object> items_of(const py::handle& original, const std::string& where,
                                 const std::string& expected) {
  const py::object value = as_nested(original);
  if (py::isinstance<py::str>(value) || PyBytes_Check(value.ptr()) ||
      PyByteArray_Check(value.ptr()) || py::isinstance<py::dict>(value) ||
      !py::isinstance<py::sequence>(value)) {
    throw py::type_error(where + ": a " + type_name(value) + ", expected " + expected);
  }
  std::vector<py::object> out;
  for (const auto& item : py::reinterpret_borrow<py::sequence>(value)) {
    out.push_back(py::reinterpret_borrow<py::object>(item));
  }
  return out;
}

// A name given as a str or as a sympy Symbol.
std::string name_of(const py::handle& value, const std::string& where) {
  if (py::isinstance<py::str>(value)) return text_without_nul(value, where);
  if (is_sympy_object(value) && flag(value, "is_Symbol")) {
    return text_without_nul(py::str(value.attr("name")), where);
  }
  throw py::type_error(where + ": a " + type_name(value) +
                       ", expected a name (a str or a sympy Symbol)");
}

// A state or input: a name, (name, unit[, description]), or
// {'name': N, 'unit': U, 'description': D}.
Variable variable_of(const py::handle& value, const std::string& where) {
  Variable v;
  if (py::isinstance<py::str>(value) || is_sympy_object(value)) {
    v.name = name_of(value, where);
    return v;
  }
  if (py::isinstance<py::dict>(value)) {
    const auto d = py::reinterpret_borrow<py::dict>(value);
    // A snapshot of the items (owned references): reading a sympy name runs
    // the user's code, which may change the dict under a live iteration.
    const auto items = py::reinterpret_steal<py::list>(PyDict_Items(d.ptr()));
    if (!items) throw py::error_already_set();
    bool has_name = false;
    for (const auto& pair : items) {
      const auto item = py::reinterpret_borrow<py::tuple>(pair);
      const py::object first = item[0], second = item[1];
      const std::string key = py::isinstance<py::str>(first)
                                  ? text_without_nul(first, where + ": a key")
                                  : std::string();
      std::string* field = key == "name"          ? &v.name
                           : key == "unit"        ? &v.unit
                           : key == "description" ? &v.description
                                                  : nullptr;
      if (field == nullptr) {
        throw py::value_error(where + ": unknown key " + std::string(py::repr(first)) +
                              " (name, unit, description)");
      }
      const std::string at = where + "['" + key + "']";
      if (key != "name" && !py::isinstance<py::str>(second)) {
        throw py::type_error(at + ": a " + type_name(second) + ", expected a str");
      }
      *field = key == "name" ? name_of(second, at) : text_without_nul(second, at);
      has_name = has_name || key == "name";
    }
    if (!has_name) throw py::value_error(where + ": no 'name' key");
    return v;
  }
  if (py::isinstance<py::tuple>(value) || py::isinstance<py::list>(value)) {
    const auto parts = py::reinterpret_borrow<py::sequence>(value);
    if (py::len(parts) < 1 || py::len(parts) > 3) {
      throw py::value_error(where + ": " + std::to_string(py::len(parts)) +
                            " items, expected (name, unit) or (name, unit, description)");
    }
    v.name = name_of(parts[0], where + "[0]");
    for (std::size_t i = 1; i < py::len(parts); ++i) {
      const std::string at = where + "[" + std::to_string(i) + "]";
      if (!py::isinstance<py::str>(parts[i])) {
        throw py::type_error(at + ": a " + type_name(parts[i]) + ", expected a str");
      }
      (i == 1 ? v.unit : v.description) = text_without_nul(parts[i], at);
    }
    return v;
  }
  throw py::type_error(where + ": a " + type_name(value) +
                       ", expected a name, (name, unit[, description]) or {'name': ..., "
                       "'unit': ..., 'description': ...}");
}

std::vector<Variable> variables_of(const py::handle& value, const std::string& where) {
  std::vector<Variable> out;
  const auto items =
      items_of(value, where, "a list of names, (name, unit) pairs or {'name': ...} dicts");
  for (std::size_t i = 0; i < items.size(); ++i) {
    out.push_back(variable_of(items[i], where + "[" + std::to_string(i) + "]"));
  }
  return out;
}

// {name: number}: the names as str or sympy Symbols, the values anything
// float() takes but a bool or a str. None: no parameters.
std::vector<std::pair<std::string, double>> parameters_of(const py::handle& value,
                                                          const std::string& where) {
  std::vector<std::pair<std::string, double>> out;
  if (value.is_none()) return out;
  if (!py::isinstance<py::dict>(value)) {
    throw py::type_error(where + ": a " + type_name(value) + ", expected a dict {name: number}");
  }
  // A snapshot: float() of a value may run code that changes the dict.
  const py::list items = py::reinterpret_steal<py::list>(PyDict_Items(value.ptr()));
  if (!items) throw py::error_already_set();
  for (const auto& pair : items) {
    const auto key = py::reinterpret_borrow<py::object>(PyTuple_GET_ITEM(pair.ptr(), 0));
    const auto number = py::reinterpret_borrow<py::object>(PyTuple_GET_ITEM(pair.ptr(), 1));
    const std::string name = name_of(key, where + ": a key");
    const std::string at = where + "['" + name + "']";
    if (PyBool_Check(number.ptr()) || py::isinstance<py::str>(number) ||
        PyBytes_Check(number.ptr())) {
      throw py::type_error(at + ": a " + type_name(number) + ", expected a number");
    }
    PyObject* as_float = PyNumber_Float(number.ptr());
    if (as_float == nullptr) {
      PyErr_Clear();
      throw py::type_error(at + ": a " + type_name(number) + ", expected a number");
    }
    const double v = PyFloat_AS_DOUBLE(as_float);
    Py_DECREF(as_float);
    if (!std::isfinite(v)) throw py::value_error(at + ": not finite, expected a finite number");
    out.emplace_back(name, v);
  }
  return out;
}

py::dict parameters_dict(const std::vector<std::pair<std::string, double>>& parameters) {
  py::dict out;
  for (const auto& [name, value] : parameters) out[py::str(name)] = value;
  return out;
}

py::list variables_list(const std::vector<Variable>& vars) {
  py::list out;
  for (const Variable& v : vars) {
    if (v.unit.empty() && v.description.empty()) {
      out.append(v.name);
      continue;
    }
    py::dict d;
    d["name"] = v.name;
    if (!v.unit.empty()) d["unit"] = v.unit;
    if (!v.description.empty()) d["description"] = v.description;
    out.append(d);
  }
  return out;
}

py::dict system_dict(const ExpressionSystemObject& s) {
  py::dict out;
  out["type"] = "expression";
  out["states"] = variables_list(s.states);
  out["inputs"] = variables_list(s.inputs);
  if (!s.parameters.empty()) out["parameters"] = parameters_dict(s.parameters);
  out["f"] = py::cast(s.f);
  out["g"] = py::cast(s.g);
  if (!s.position.empty()) out["position"] = py::cast(s.position);
  if (s.speed) out["speed"] = *s.speed;
  return out;
}

py::dict barrier_dict(const ExpressionBarrierObject& b) {
  py::dict out;
  out["type"] = "expression";
  out["h"] = b.h;
  if (!b.parameters.empty()) out["parameters"] = parameters_dict(b.parameters);
  return out;
}

// The key of a problem line "FILE:LINE:COL: KEY: what (expected)" read as
// the file NAME: what follows the location up to the next ": ".
std::string problem_key(const std::string& line, const std::string& name) {
  if (line.compare(0, name.size() + 1, name + ":") != 0) return "";
  std::size_t at = line.find(": ", name.size());
  if (at == std::string::npos) return "";
  at += 2;
  const std::size_t end = line.find(": ", at);
  return line.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

bool under(const std::string& key, const std::string& prefix) {
  return key == prefix || key.compare(0, prefix.size() + 1, prefix + ".") == 0;
}

// DOCUMENT (a scenario dict) validated as the file NAME, as from_dict
// validates it; only the problems under one of PREFIXES are raised (the rest
// of the document is scaffolding that makes it a whole scenario).
void check_document(const py::dict& document, const std::string& name,
                    const std::vector<std::string>& prefixes) {
  const std::string text = scenario_yaml(document);
  try {
    sim::load_scenario_text(text, name, {});
  } catch (const InputError& e) {
    std::istringstream lines(e.what());
    std::string kept;
    for (std::string line; std::getline(lines, line);) {
      // The scaffolding's start is all zeros, not the user's: the checks at
      // the initial state (finite f, g and h, no kink) wait for the scenario.
      if (line.find(" at the initial state") != std::string::npos) continue;
      const std::string key = problem_key(line, name);
      for (const auto& prefix : prefixes) {
        if (under(key, prefix)) {
          kept += line + "\n";
          break;
        }
      }
    }
    if (!kept.empty()) {
      kept.pop_back();
      throw InputError(kept);
    }
  }
}

// The scaffolding around a model: every input's bounds (an expression system
// has none of its own) and no filter, which would need a barrier.
py::dict scenario_around(const ExpressionSystemObject& s) {
  py::dict document;
  document["model"] = system_dict(s);
  py::dict bounds;
  for (const Variable& u : s.inputs) bounds[py::str(u.name)] = py::make_tuple(-1.0, 1.0);
  document["input_bounds"] = bounds;
  py::dict filter;
  filter["type"] = "none";
  document["filter"] = filter;
  return document;
}

ExpressionSystemObject make_system(const py::object& states, const py::object& inputs,
                                   const py::object& f, const py::object& g,
                                   const py::object& parameters, const py::object& position,
                                   const py::object& speed) {
  ExpressionSystemObject s;
  s.states = variables_of(states, "states");
  s.inputs = variables_of(inputs, "inputs");
  s.parameters = parameters_of(parameters, "parameters");
  const auto f_items = items_of(f, "f", "a list of one expression a state");
  for (std::size_t i = 0; i < f_items.size(); ++i) {
    const std::string at = "f[" + std::to_string(i) + "]";
    // A sympy column's tolist() holds one-item rows.
    py::object item = f_items[i];
    if (py::isinstance<py::list>(item) && py::len(item) == 1) item = item[py::int_(0)];
    s.f.push_back(expression_text(item, at));
  }
  const auto rows = items_of(g, "g", "a list of rows, one a state, of one expression an input");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string at = "g[" + std::to_string(i) + "]";
    const auto entries = items_of(rows[i], at, "a row: a list of one expression an input");
    std::vector<std::string> row;
    for (std::size_t j = 0; j < entries.size(); ++j) {
      row.push_back(expression_text(entries[j], at + "[" + std::to_string(j) + "]"));
    }
    s.g.push_back(std::move(row));
  }
  if (!position.is_none()) {
    const auto names = items_of(position, "position", "[X, Y]: two state names");
    for (std::size_t i = 0; i < names.size(); ++i) {
      s.position.push_back(name_of(names[i], "position[" + std::to_string(i) + "]"));
    }
  }
  if (!speed.is_none()) s.speed = expression_text(speed, "speed");
  check_document(scenario_around(s), "<System>", {"model"});
  return s;
}

// The declared names of a syntax check: each unknown name the parser meets
// becomes a parameter, until the text parses or fails for another reason.
// Returns the parser's error, or nothing.
std::optional<expression::ParseError> syntax_error(const std::string& text) {
  expression::Declarations declarations;
  declarations.time = "t";
  for (int attempt = 0; attempt <= expression::kMaxParameters; ++attempt) {
    try {
      expression::parse(text, expression::SymbolTable(declarations));
      return std::nullopt;
    } catch (const expression::ParseError& e) {
      const std::string& message = e.message();
      const std::string unknown = "unknown name '";
      if (message.compare(0, unknown.size(), unknown) != 0) return e;
      const std::size_t end = message.find('\'', unknown.size());
      declarations.parameters.push_back(message.substr(unknown.size(), end - unknown.size()));
    } catch (const expression::NameError&) {
      return std::nullopt;  // too many names to declare: the scenario's check says which
    }
  }
  return std::nullopt;
}

ExpressionBarrierObject make_barrier(const py::object& h, const py::object& parameters,
                                     const py::object& system) {
  ExpressionBarrierObject b;
  b.h = expression_text(h, "h");
  b.parameters = parameters_of(parameters, "parameters");
  if (!system.is_none()) {
    // The whole check, on that system: as the scenario will make it.
    if (!py::isinstance<ExpressionSystemObject>(system)) {
      throw py::type_error("system: a " + type_name(system) + ", expected a hocbf.System or None");
    }
    const auto& s = system.cast<const ExpressionSystemObject&>();
    py::dict document = scenario_around(s);
    document["barriers"] = py::make_tuple(barrier_dict(b));
    check_document(document, "<Barrier>", {"barriers"});
    return b;
  }
  // Without a system the names cannot be checked, the syntax can: the
  // column is inside h (line 1 of the text h alone).
  if (auto e = syntax_error(b.h)) {
    throw InputError("<Barrier>:1:" + std::to_string(e->column() + 1) + ": h: " + e->message() +
                     " (an expression of the states, parameters, t and pi)");
  }
  return b;
}

std::string quoted_list(const std::vector<Variable>& vars) {
  std::string out;
  for (const Variable& v : vars) out += (out.empty() ? "" : ", ") + v.name;
  return out;
}

}  // namespace

std::optional<py::object> expression_object_dict(const py::handle& value) {
  if (py::isinstance<ExpressionSystemObject>(value)) {
    return system_dict(value.cast<const ExpressionSystemObject&>());
  }
  if (py::isinstance<ExpressionBarrierObject>(value)) {
    return barrier_dict(value.cast<const ExpressionBarrierObject&>());
  }
  return std::nullopt;
}

py::object system_object(const model::System& system) {
  const auto* expression = dynamic_cast<const model::ExpressionSystemModel*>(&system);
  if (expression == nullptr) return py::none();
  const model::ExpressionSystemDefinition& d = expression->definition();
  ExpressionSystemObject s;
  for (const auto& v : d.states) s.states.push_back({v.name, v.unit, v.meaning});
  for (const auto& v : d.inputs) s.inputs.push_back({v.name, v.unit, v.meaning});
  for (std::size_t k = 0; k < d.parameter_info.size(); ++k) {
    s.parameters.emplace_back(d.parameter_info[k].name, d.parameters[k]);
  }
  for (const auto& e : d.f) s.f.push_back(e.text);
  const std::size_t m = d.inputs.size();
  for (std::size_t i = 0; i < d.states.size(); ++i) {
    std::vector<std::string> row;
    for (std::size_t j = 0; j < m; ++j) row.push_back(d.g[i * m + j].text);
    s.g.push_back(std::move(row));
  }
  if (d.position_x >= 0) {
    s.position = {d.states[static_cast<std::size_t>(d.position_x)].name,
                  d.states[static_cast<std::size_t>(d.position_y)].name};
  }
  if (d.has_speed) s.speed = d.speed.text;
  return py::cast(std::move(s));
}

void bind_expression_objects(py::module_& m) {
  py::class_<ExpressionSystemObject>(
      m, "System",
      "An expression system x' = f(x) + g(x) u (the scenario's model: {type: expression, ...}), "
      "checked now as the scenario reader checks it. Pass it as the 'model' of "
      "hocbf.Scenario.from_dict (or its to_dict()).")
      .def(py::init(&make_system), py::arg("states"), py::arg("inputs"), py::arg("f"), py::arg("g"),
           py::arg("parameters") = py::none(), py::arg("position") = py::none(),
           py::arg("speed") = py::none(),
           "states, inputs: lists of names, (name, unit[, description]) or {'name', 'unit', "
           "'description'} dicts; f: one expression a state; g: one row a state of one expression "
           "an input; parameters: {name: number}; position: [X, Y] state names; speed: an "
           "expression. An expression is a str in the scenario's syntax, a number, or a sympy "
           "expression (printed to that syntax). Raises hocbf.ScenarioError with the command "
           "line's message ('<System>:LINE:COL: model.f.2: ...', LINE:COL in "
           "hocbf.Scenario.dict_to_yaml({'model': system.to_dict()})), TypeError or ValueError "
           "for an argument of the wrong type.")
      .def(
          "to_dict", [](const ExpressionSystemObject& s) { return system_dict(s); },
          "The model: entry as a dict of the scenario file's keys")
      .def_property_readonly("states",
                             [](const ExpressionSystemObject& s) {
                               py::list out;
                               for (const auto& v : s.states) out.append(v.name);
                               return out;
                             })
      .def_property_readonly("inputs",
                             [](const ExpressionSystemObject& s) {
                               py::list out;
                               for (const auto& v : s.inputs) out.append(v.name);
                               return out;
                             })
      .def_property_readonly("state_units",
                             [](const ExpressionSystemObject& s) {
                               py::list out;
                               for (const auto& v : s.states) out.append(v.unit);
                               return out;
                             })
      .def_property_readonly("input_units",
                             [](const ExpressionSystemObject& s) {
                               py::list out;
                               for (const auto& v : s.inputs) out.append(v.unit);
                               return out;
                             })
      .def_property_readonly(
          "parameters",
          [](const ExpressionSystemObject& s) { return parameters_dict(s.parameters); })
      .def_property_readonly(
          "f", [](const ExpressionSystemObject& s) { return py::cast(s.f); },
          "The texts of f, one a state (a sympy expression as printed)")
      .def_property_readonly(
          "g", [](const ExpressionSystemObject& s) { return py::cast(s.g); },
          "The texts of g, one row a state")
      .def_property_readonly("position",
                             [](const ExpressionSystemObject& s) -> py::object {
                               if (s.position.empty()) return py::none();
                               return py::cast(s.position);
                             })
      .def_property_readonly("speed",
                             [](const ExpressionSystemObject& s) -> py::object {
                               if (!s.speed) return py::none();
                               return py::str(*s.speed);
                             })
      .def("__repr__", [](const ExpressionSystemObject& s) {
        return text_of("<hocbf.System states [" + quoted_list(s.states) + "], inputs [" +
                       quoted_list(s.inputs) + "]>");
      });

  py::class_<ExpressionBarrierObject>(
      m, "Barrier",
      "An expression barrier h(x, t) >= 0 (the scenario's barriers: [{type: expression, ...}]). "
      "Pass it in the 'barriers' list of hocbf.Scenario.from_dict (or its to_dict()).")
      .def(py::init(&make_barrier), py::arg("h"), py::arg("parameters") = py::none(),
           py::arg("system") = py::none(),
           "h: a str in the scenario's syntax, a number, or a sympy expression (printed to that "
           "syntax); parameters: {name: number}. Checked now: its syntax alone (ScenarioError "
           "'<Barrier>:1:COL: h: ...', COL inside h), or, with system (a hocbf.System), "
           "everything the scenario reader checks ('<Barrier>:LINE:COL: barriers.0.h: ...').")
      .def(
          "to_dict", [](const ExpressionBarrierObject& b) { return barrier_dict(b); },
          "The barriers: entry as a dict of the scenario file's keys")
      .def_property_readonly(
          "h", [](const ExpressionBarrierObject& b) { return b.h; },
          "The text of h (a sympy expression as printed)")
      .def_property_readonly(
          "parameters",
          [](const ExpressionBarrierObject& b) { return parameters_dict(b.parameters); })
      .def("__repr__", [](const ExpressionBarrierObject& b) {
        return text_of("<hocbf.Barrier h = " + b.h + ">");
      });

  m.def(
      "expression_text",
      [](const py::object& expression) { return expression_text(expression, "expression"); },
      py::arg("expression"),
      "The text of EXPRESSION in the scenario's syntax: a str as it is, a number as its "
      "shortest text, a sympy expression printed (what hocbf.System and hocbf.Barrier store). "
      "ValueError for what the syntax cannot express.");
}

}  // namespace hocbf::python
