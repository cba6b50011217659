// params.hpp: named, documented, range-checked parameters bound to the members of plain config
// structs, so that every experiment program can list them (--params) and set them (--set K=V).
// Header-only, no dependencies beyond the standard library.
#pragma once

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

namespace playful {

/// Bad user input: an unknown name, a malformed or out-of-range value. Programs print what() and
/// exit 2.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses a whole string as a finite double; throws InputError naming `what` on failure.
inline double parse_real(const std::string& text, const std::string& what) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || p != e)
    throw InputError(what + ": '" + text + "' is not a number");
  if (!std::isfinite(v)) throw InputError(what + ": '" + text + "' is not finite");
  return v;
}

/// Parses a whole string as an integer; throws InputError naming `what` on failure.
inline long long parse_int(const std::string& text, const std::string& what) {
  long long v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  if (text.empty() || ec != std::errc() || p != e)
    throw InputError(what + ": '" + text + "' is not an integer");
  return v;
}

/// Parses true/false/1/0/yes/no/on/off; throws InputError naming `what` otherwise.
inline bool parse_bool(const std::string& text, const std::string& what) {
  if (text == "1" || text == "true" || text == "yes" || text == "on") return true;
  if (text == "0" || text == "false" || text == "no" || text == "off") return false;
  throw InputError(what + ": '" + text + "' is not a boolean (true/false)");
}

/// Formats a double so that parse_real gives back exactly the same value.
inline std::string format_real(double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, p);
}

/// One named parameter: how to read, write and describe it.
struct Param {
  std::string name;           ///< dotted name, e.g. "dog.power_factor"
  std::string type;           ///< "real", "int", "bool" or "choice"
  std::string unit;           ///< SI unit or "-" for none
  std::string range;          ///< human-readable range, e.g. "[0, 10]" or "step|quick"
  std::string description;    ///< one line
  std::string default_value;  ///< the value when bound, as text
  std::function<void(const std::string&)> set;  ///< parse, range-check and store; throws InputError
  std::function<std::string()> get;             ///< the current value as text
};

/// A table of parameters bound to config members. The bound structs must outlive the table.
class ParamTable {
 public:
  /// Binds a real member with its inclusive range [lo, hi].
  void real(const std::string& name, double& member, double lo, double hi, const std::string& unit,
            const std::string& description) {
    double* p = &member;
    // std::string("[").append(...): gcc 12 warns falsely (-Wrestrict) on "[" + std::string
    add({name, "real", unit,
         std::string("[").append(format_real(lo)) + ", " + format_real(hi) + "]", description,
         format_real(member),
         [p, lo, hi, name](const std::string& t) {
           double v = parse_real(t, name);
           if (v < lo || v > hi)
             throw InputError(name + ": " + t + " is out of range [" + format_real(lo) + ", " +
                              format_real(hi) + "]");
           *p = v;
         },
         [p] { return format_real(*p); }});
  }

  /// Binds an integer member with its inclusive range [lo, hi].
  template <class Int>
  void integer(const std::string& name, Int& member, long long lo, long long hi,
               const std::string& unit, const std::string& description) {
    Int* p = &member;
    add({name, "int", unit,
         std::string("[").append(std::to_string(lo)) + ", " + std::to_string(hi) + "]", description,
         std::to_string(member),
         [p, lo, hi, name](const std::string& t) {
           long long v = parse_int(t, name);
           if (v < lo || v > hi)
             throw InputError(name + ": " + t + " is out of range [" + std::to_string(lo) + ", " +
                              std::to_string(hi) + "]");
           *p = static_cast<Int>(v);
         },
         [p] { return std::to_string(*p); }});
  }

  /// Binds a boolean member.
  void flag(const std::string& name, bool& member, const std::string& description) {
    bool* p = &member;
    add({name, "bool", "-", "true|false", description, member ? "true" : "false",
         [p, name](const std::string& t) { *p = parse_bool(t, name); },
         [p] { return std::string(*p ? "true" : "false"); }});
  }

  /// Binds an enum member to a list of (word, value) choices.
  template <class E>
  void choice(const std::string& name, E& member, std::vector<std::pair<std::string, E>> choices,
              const std::string& description) {
    E* p = &member;
    std::string range;
    std::string def;
    for (const auto& [w, v] : choices) {
      range += (range.empty() ? "" : "|") + w;
      if (v == member) def = w;
    }
    add({name, "choice", "-", range, description, def,
         [p, choices, name, range](const std::string& t) {
           for (const auto& [w, v] : choices)
             if (w == t) {
               *p = v;
               return;
             }
           throw InputError(name + ": '" + t + "' is not one of " + range);
         },
         [p, choices] {
           for (const auto& [w, v] : choices)
             if (v == *p) return w;
           return std::string("?");
         }});
  }

  /// Sets a parameter by name from text; throws InputError on an unknown name or a bad value.
  void set(const std::string& name, const std::string& value) {
    for (auto& p : params_)
      if (p.name == name) {
        if (value.empty()) throw InputError(name + ": empty value");
        p.set(value);
        return;
      }
    throw InputError("unknown parameter '" + name + "' (see --params)");
  }

  /// Parses "KEY=VALUE" and sets it; throws InputError when malformed.
  void set_assignment(const std::string& assignment) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + assignment + "': expected KEY=VALUE");
    set(assignment.substr(0, eq), assignment.substr(eq + 1));
  }

  /// True when a parameter of this name is bound.
  bool has(const std::string& name) const {
    for (const auto& p : params_)
      if (p.name == name) return true;
    return false;
  }

  /// The current value of a parameter as text; throws InputError for an unknown name.
  std::string get(const std::string& name) const {
    for (const auto& p : params_)
      if (p.name == name) return p.get();
    throw InputError("unknown parameter '" + name + "'");
  }

  /// All bound parameters, in binding order.
  const std::vector<Param>& params() const { return params_; }

  /// A readable listing: name, type, default, range, unit, description, one per line.
  std::string listing() const {
    std::ostringstream os;
    for (const auto& p : params_)
      os << p.name << " = " << p.get() << "  (" << p.type << ", default " << p.default_value
         << ", range " << p.range << ", unit " << p.unit << ")  " << p.description << "\n";
    return os.str();
  }

 private:
  void add(Param p) {
    if (has(p.name)) throw std::logic_error("parameter bound twice: " + p.name);
    params_.push_back(std::move(p));
  }
  std::vector<Param> params_;
};

}  // namespace playful
