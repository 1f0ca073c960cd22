// Reading a TOML file into plain structs with errors that name the file, the
// line and the key ("scene.toml:12: bed.size_x must be in [0.001, 10]").
// Every key is optional (the struct's default stays); unknown keys are
// reported as typos. Shared by the CAN node's configuration and the DEM
// simulator's scene files.
#pragma once
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <toml++/toml.h>
#include <utility>
#include <vector>

namespace malt::config {

struct TomlReader {
  const toml::table& root;
  std::string source;
  std::string error;

  /// Parses `text`; on a syntax error returns false with "source:line: what".
  static bool parse(const std::string& text, const std::string& source, toml::table& out, std::string& error) {
    try {  // Debian's toml++ reports syntax errors by exception
      out = toml::parse(text, source);
    } catch (const toml::parse_error& e) {
      error = source + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description());
      return false;
    }
    return true;
  }

  /// "source:line: " for a node of the file; "source: " for none (a value
  /// that is the struct's default has no line to name).
  std::string where(const toml::node* n) const {
    if (n == nullptr) return source + ": ";
    return source + ":" + std::to_string(n->source().begin.line) + ": ";
  }
  /// The first of `keys` the file sets (for an error about a combination:
  /// the line of a key that takes part in it), or nullptr.
  const toml::node* first_of(std::initializer_list<const char*> keys) const {
    for (const char* k : keys)
      if (const toml::node* n = at(k)) return n;
    return nullptr;
  }
  bool fail(const toml::node* n, const std::string& key, const std::string& what) {
    if (error.empty()) error = where(n) + key + " " + what;
    return false;
  }
  const toml::node* at(const std::string& key) const { return root.at_path(key).node(); }

  bool number(const std::string& key, double& out, double lo, double hi) {
    const toml::node* n = at(key);
    if (n == nullptr) return true;  // optional: keep the default
    std::optional<double> v = n->value<double>();
    if (!v || !(n->is_floating_point() || n->is_integer())) return fail(n, key, "must be a number");
    if (!std::isfinite(*v) || *v < lo || *v > hi)
      return fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = *v;
    return true;
  }
  template <typename Int>
  bool integer(const std::string& key, Int& out, long long lo, long long hi) {
    const toml::node* n = at(key);
    if (n == nullptr) return true;
    if (!n->is_integer()) return fail(n, key, "must be an integer");
    const long long v = *n->value<long long>();
    if (v < lo || v > hi) return fail(n, key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    out = static_cast<Int>(v);
    return true;
  }
  bool boolean(const std::string& key, bool& out) {
    const toml::node* n = at(key);
    if (n == nullptr) return true;
    if (!n->is_boolean()) return fail(n, key, "must be true or false");
    out = *n->value<bool>();
    return true;
  }
  bool text(const std::string& key, std::string& out) {
    const toml::node* n = at(key);
    if (n == nullptr) return true;
    if (!n->is_string()) return fail(n, key, "must be a string");
    out = *n->value<std::string>();
    return true;
  }
  /// An array of numbers, each in [lo, hi], with at least `min_size` entries.
  bool numbers(const std::string& key, std::vector<double>& out, double lo, double hi, std::size_t min_size) {
    const toml::node* n = at(key);
    if (n == nullptr) return true;
    const toml::array* a = n->as_array();
    if (a == nullptr) return fail(n, key, "must be an array of numbers");
    std::vector<double> v;
    for (const toml::node& e : *a) {
      std::optional<double> x = e.value<double>();
      if (!x || !std::isfinite(*x) || *x < lo || *x > hi)
        return fail(&e, key, "entries must be numbers in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
      v.push_back(*x);
    }
    if (v.size() < min_size) return fail(n, key, "needs at least " + std::to_string(min_size) + " entries");
    out = v;
    return true;
  }
  template <typename E>
  bool choice(const std::string& key, E& out, std::initializer_list<std::pair<const char*, E>> options) {
    using Option = std::pair<const char*, E>;
    return choice(key, out, options.begin(), options.end(), &Option::first, &Option::second);
  }
  /// A value named by one row of a table (e.g. malt::kShapes, &ShapeInfo::name,
  /// &ShapeInfo::shape): `name` and `value` pick the row's two members.
  template <typename E, typename Row, std::size_t N, typename Name>
  bool choice(const std::string& key, E& out, const Row (&rows)[N], Name Row::*name, E Row::*value) {
    return choice(key, out, rows, rows + N, name, value);
  }
  template <typename E, typename Row, typename Name>
  bool choice(const std::string& key, E& out, const Row* begin, const Row* end, Name Row::*name, E Row::*value) {
    std::string s;
    const toml::node* n = at(key);
    if (n == nullptr) return true;
    if (!text(key, s)) return false;
    std::string names;
    for (const Row* o = begin; o != end; ++o) {
      if (s == o->*name) {
        out = o->*value;
        return true;
      }
      names += std::string(names.empty() ? "" : ", ") + (o->*name);
    }
    return fail(n, key, "must be one of " + names + " (got \"" + s + "\")");
  }
  /// An angle given in degrees in the file, kept in radians.
  bool degrees(const std::string& key, double& rad, double lo, double hi) {
    constexpr double kDeg = 3.14159265358979323846 / 180.0;
    double deg = rad / kDeg;
    if (!number(key, deg, lo, hi)) return false;
    rad = deg * kDeg;
    return true;
  }
  /// Every "section.key" of the file must be one of `known` (names or a range
  /// of names); the section `except` (if any) is left to its own reader.
  template <typename Names = std::initializer_list<const char*>>
  bool known_keys(const Names& known, const char* except = nullptr) {
    for (const auto& [section, value] : root) {
      if (except != nullptr && section.str() == except) continue;
      const toml::table* t = value.as_table();
      if (t == nullptr) return fail(&value, std::string(section.str()), "must be a [section]");
      for (const auto& [key, v] : *t) {
        const std::string full = std::string(section.str()) + "." + std::string(key.str());
        bool ok = false;
        for (const auto& k : known) ok = ok || full == k;
        if (!ok) return fail(&v, full, "is not a known key");
      }
    }
    return true;
  }
};

}  // namespace malt::config
