// params.hpp: named, documented, range-checked parameters bound to the members of plain config
// structs. A config's bind() is the one declaration of each of its parameters: its name, type,
// default (the member's value when bound), range, unit and description, one line each:
//
//   t.real(p + ".neck_power", neck_power, Range::positive(1000), "N m", "neck servo torque");
//
// Everything else is derived from that line: --params lists it, --set K=V parses and checks it,
// and validate() checks the member's current value against the same range. A check that
// compares members (a barrier beyond the one inside it) is registered in bind() with check().
// Header-only, no dependencies beyond the standard library.
#pragma once

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <system_error>
#include <type_traits>
#include <utility>
#include <vector>

#include "playful/errors.hpp"

namespace playful {

/// Parses a whole string as a finite double; throws InputError naming `what` on failure.
inline double parse_real(const std::string& text, const std::string& what) {
  double v = 0;
  const char* b = text.data();
  const char* e = b + text.size();
  auto [p, ec] = std::from_chars(b, e, v);
  // a number too large or too small for a double reads as out of range
  if (!text.empty() && ec == std::errc::result_out_of_range && p == e)
    throw InputError(what + ": '" + text + "' is out of the range of a double (about 2.2e-308 .. " +
                     "1.8e308 in magnitude)");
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
  throw InputError(what + ": '" + text + "' is not a boolean (true/false, yes/no, on/off or 1/0)");
}

/// Formats a double so that parse_real gives back exactly the same value.
inline std::string format_real(double v) {
  char buf[32];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, p);
}

/// An interval of real values, each end closed or open, written as in mathematics: "[0, 1]",
/// "(0, 1000]". `{lo, hi}` is the closed interval; an end may be infinite.
struct Range {
  double lo;             ///< lower end
  double hi;             ///< upper end
  bool lo_open = false;  ///< lo itself is excluded
  bool hi_open = false;  ///< hi itself is excluded
  /// [lo, hi]
  constexpr Range(double lo_end, double hi_end, bool lo_excluded = false, bool hi_excluded = false)
      : lo(lo_end), hi(hi_end), lo_open(lo_excluded), hi_open(hi_excluded) {}
  /// [lo, hi]
  static constexpr Range closed(double lo, double hi) { return {lo, hi}; }
  /// (lo, hi)
  static constexpr Range open(double lo, double hi) { return {lo, hi, true, true}; }
  /// (lo, hi]
  static constexpr Range open_closed(double lo, double hi) { return {lo, hi, true, false}; }
  /// [lo, hi)
  static constexpr Range closed_open(double lo, double hi) { return {lo, hi, false, true}; }
  /// (0, hi]: greater than zero
  static constexpr Range positive(double hi) { return open_closed(0, hi); }
  /// true when v lies in the interval (never for NaN)
  constexpr bool contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  /// the interval as text, e.g. "(0, 1000]"
  std::string text() const {
    // appended piece by piece: gcc 12 warns falsely (-Wrestrict) on "[" + std::string
    std::string s(lo_open ? "(" : "[");
    s.append(format_real(lo)).append(", ").append(format_real(hi)).append(hi_open ? ")" : "]");
    return s;
  }
};

/// An inclusive interval of integers: "[1, 100]".
struct Count {
  long long lo;  ///< smallest allowed value
  long long hi;  ///< largest allowed value
  /// true when lo <= v <= hi
  constexpr bool contains(long long v) const { return v >= lo && v <= hi; }
  /// the interval as text, e.g. "[1, 100]"
  std::string text() const {
    std::string s("[");
    s.append(std::to_string(lo)).append(", ").append(std::to_string(hi)).append("]");
    return s;
  }
};

/// One named parameter: how to read, write, check and describe it.
struct Param {
  std::string name;           ///< dotted name, e.g. "dog.power_factor"
  std::string type;           ///< "real", "int", "bool", "choice" or "reals" (a list)
  std::string unit;           ///< SI unit or "-" for none
  std::string range;          ///< the range as text, e.g. "(0, 10]" or "step|quick"
  std::string description;    ///< one line
  std::string default_value;  ///< the value when bound, as text
  std::function<void(const std::string&)> set;  ///< parse, range-check and store; throws InputError
  std::function<std::string()> get;             ///< the current value as text
  std::function<void()> check;  ///< checks the current value; throws InputError naming it
};

/// A table of parameters bound to config members. The bound structs must outlive the table.
class ParamTable {
 public:
  /// Binds a real member to `range`.
  void real(const std::string& name, double& member, Range range, const std::string& unit,
            const std::string& description) {
    double* p = &member;
    add({name, "real", unit, range.text(), description, format_real(member),
         [p, range, name](const std::string& t) {
           const double v = parse_real(t, name);
           if (!range.contains(v)) throw out_of_range(name, t, range.text());
           *p = v;
         },
         [p] { return format_real(*p); },
         [p, range, name] {
           if (!range.contains(*p)) throw out_of_range(name, format_real(*p), range.text());
         }});
  }

  /// Binds an integer member to `range`.
  template <class Int>
  void integer(const std::string& name, Int& member, Count range, const std::string& unit,
               const std::string& description) {
    Int* p = &member;
    add({name, "int", unit, range.text(), description, std::to_string(member),
         [p, range, name](const std::string& t) {
           const long long v = parse_int(t, name);
           if (!range.contains(v)) throw out_of_range(name, t, range.text());
           *p = static_cast<Int>(v);
         },
         [p] { return std::to_string(*p); },
         [p, range, name] {
           // compared as the member's own type, so that no large unsigned value wraps
           if (!(*p >= static_cast<Int>(range.lo) && *p <= static_cast<Int>(range.hi)))
             throw out_of_range(name, std::to_string(*p), range.text());
         }});
  }

  /// Binds a boolean member.
  void flag(const std::string& name, bool& member, const std::string& description) {
    bool* p = &member;
    add({name, "bool", "-", "true|false", description, member ? "true" : "false",
         [p, name](const std::string& t) { *p = parse_bool(t, name); },
         [p] { return std::string(*p ? "true" : "false"); }, [] {}});
  }

  /// Binds a member to a list of (word, value) choices: an enum, or a string from a fixed set.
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
         },
         [p, choices, name, range] {
           for (const auto& [w, v] : choices)
             if (v == *p) return;
           // a word can be shown as it is; an enum by its number
           std::string value;
           if constexpr (std::is_convertible_v<E, std::string>)
             value = "'" + std::string(*p) + "'";
           else
             value = std::to_string(static_cast<long long>(*p));
           throw InputError(name + ": " + value + " is not one of " + range);
         }});
  }

  /// Binds a list of reals, written "a,b,c": each value in `range`, `size` values.
  void reals(const std::string& name, std::vector<double>& member, Range range, Count size,
             const std::string& unit, const std::string& description) {
    std::vector<double>* p = &member;
    const std::string text =
        std::to_string(size.lo) + ".." + std::to_string(size.hi) + " values in " + range.text();
    auto check_list = [range, size, name](const std::vector<double>& v, const std::string& t) {
      if (!size.contains(static_cast<long long>(v.size())))
        throw InputError(name + ": '" + t + "' has " + std::to_string(v.size()) + " values, not " +
                         size.text());
      for (double x : v)
        if (!range.contains(x))
          throw InputError(name + ": " + format_real(x) + " in '" + t + "' is out of range " +
                           range.text());
    };
    add({name, "reals", unit, text, description, join(member),
         [p, name, check_list](const std::string& t) {
           std::vector<double> v;
           std::size_t start = 0;
           while (true) {
             const std::size_t comma = t.find(',', start);
             v.push_back(parse_real(t.substr(start, comma - start), name));
             if (comma == std::string::npos) break;
             start = comma + 1;
           }
           check_list(v, t);
           *p = std::move(v);
         },
         [p] { return join(*p); }, [p, check_list] { check_list(*p, join(*p)); }});
  }

  /// Registers a check that compares members (e.g. a barrier beyond the one inside it); it
  /// throws InputError naming the full key of the member at fault. validate() runs it.
  void check(std::function<void()> f) { checks_.push_back(std::move(f)); }

  /// Records that a parameter was renamed: setting `old_name` fails with a message naming
  /// `new_name`.
  void renamed(const std::string& old_name, const std::string& new_name) {
    renames_.emplace_back(old_name, new_name);
  }

  /// Records that every parameter under a prefix was renamed: setting `old_prefix` + X fails with
  /// a message naming `new_prefix` + X (e.g. "controller." to "brain.homeokinesis.").
  void renamed_prefix(const std::string& old_prefix, const std::string& new_prefix) {
    prefix_renames_.emplace_back(old_prefix, new_prefix);
  }

  /// Checks every bound member's current value against its declaration, then runs the checks
  /// registered with check(); throws InputError naming the first bad key and its value.
  void validate() const {
    for (const auto& p : params_) p.check();
    for (const auto& f : checks_) f();
  }

  /// Sets a parameter by name from text; throws InputError on an unknown name or a bad value.
  void set(const std::string& name, const std::string& value) {
    for (auto& p : params_)
      if (p.name == name) {
        if (value.empty()) throw InputError(name + ": empty value");
        p.set(value);
        return;
      }
    for (const auto& [old_name, new_name] : renames_)
      if (old_name == name) throw InputError(name + ": renamed to " + new_name);
    // a key under a renamed prefix answers with its new name, when there is one
    const std::string now = current_name(name);
    if (now != name && has(now)) throw InputError(name + ": renamed to " + now);
    throw InputError("unknown parameter '" + name + "' (see --params)");
  }

  /// Parses "KEY=VALUE" and sets it; throws InputError when malformed.
  void set_assignment(const std::string& assignment) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + assignment + "': expected KEY=VALUE");
    set(assignment.substr(0, eq), assignment.substr(eq + 1));
  }

  /// The name a renamed parameter has now (renamed(), renamed_prefix()), or `name` itself.
  std::string current_name(const std::string& name) const {
    for (const auto& [old_name, new_name] : renames_)
      if (old_name == name) return new_name;
    for (const auto& [old_prefix, new_prefix] : prefix_renames_)
      if (name.size() > old_prefix.size() && name.starts_with(old_prefix))
        return new_prefix + name.substr(old_prefix.size());
    return name;
  }

  /// True when a parameter of this name is bound.
  bool has(const std::string& name) const { return find(name) != nullptr; }

  /// The current value of a parameter as text; throws InputError for an unknown name.
  std::string get(const std::string& name) const {
    if (const Param* p = find(name)) return p->get();
    throw InputError("unknown parameter '" + name + "'");
  }

  /// The parameter of this name, or null.
  const Param* find(const std::string& name) const {
    for (const auto& p : params_)
      if (p.name == name) return &p;
    return nullptr;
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
  static InputError out_of_range(const std::string& name, const std::string& value,
                                 const std::string& range) {
    return InputError(name + ": " + value + " is out of range " + range);
  }
  static std::string join(const std::vector<double>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      s += format_real(v[i]);
    }
    return s;
  }
  void add(Param p) {
    if (has(p.name)) throw std::logic_error("parameter bound twice: " + p.name);
    params_.push_back(std::move(p));
  }
  std::vector<Param> params_;
  std::vector<std::function<void()>> checks_;
  std::vector<std::pair<std::string, std::string>> renames_;
  std::vector<std::pair<std::string, std::string>> prefix_renames_;
};

/// Checks a config against its own declaration: binds a copy under `prefix` (as many prefix
/// arguments as its bind() takes) and validates that table, so that every message names the
/// full key. The one implementation of every config's validate().
template <class Config, class... Prefix>
void validate_bound(const Config& config, const Prefix&... prefix) {
  Config copy = config;
  ParamTable table;
  copy.bind(table, prefix...);
  table.validate();
}

}  // namespace playful
