/// @file yaml_field.h
/// Strict YAML reading for rossini's data files: a node that knows its file and key path, so that every
/// validation error names both ("<file>: tasks[3].robot.time: must be > 0").
#pragma once

#include "rossini_core/geometry.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace rossini_core {

/// A validation error naming the file, the line and column where the YAML node starts (when known, 1-based), the key
/// (a path like `tasks[3].goals[0]`) and the reason: "<file>:<line>:<column>: <key>: <reason>", as compilers write.
class DescriptionError : public std::runtime_error {
 public:
  DescriptionError(const std::string& file, const std::string& key, const std::string& reason, int line = 0,
                   int column = 0);
  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }
  int line() const { return line_; }  ///< 0: unknown
  int column() const { return column_; }

 private:
  std::string file_, key_, reason_;
  int line_, column_;
};

/// A YAML node together with the file and the key path that led to it, so that every error names both.
class Field {
 public:
  Field(YAML::Node node, std::string file, std::string key)
      : node_(std::move(node)), file_(std::move(file)), key_(std::move(key)) {}

  [[noreturn]] void fail(const std::string& reason) const { failAt(node_, key_, reason); }
  const std::string& key() const { return key_; }
  const std::string& file() const { return file_; }
  bool isNull() const { return !node_ || node_.IsNull(); }

  /// A required member of a map.
  Field operator[](const std::string& name) const {
    requireMap();
    const YAML::Node child = node_[name];
    if (!child) failAt(node_, join(name), "missing required key");
    return Field(child, file_, join(name));
  }
  bool has(const std::string& name) const { return node_.IsMap() && node_[name]; }
  std::optional<Field> optional(const std::string& name) const {
    requireMap();
    if (!node_[name]) return std::nullopt;
    return Field(node_[name], file_, join(name));
  }
  /// Rejects keys outside `allowed` (catches typos that would otherwise be silently ignored).
  void allowKeys(std::initializer_list<const char*> allowed) const {
    requireMap();
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return k == a; }) == allowed.end()) {
        std::string list;
        for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        failAt(kv.first, join(k), "unknown key (allowed: " + list + ")");
      }
    }
  }
  std::vector<Field> list() const {
    if (!node_.IsSequence()) fail("expected a list");
    std::vector<Field> out;
    for (std::size_t i = 0; i < node_.size(); ++i)
      out.emplace_back(node_[i], file_, key_ + "[" + std::to_string(i) + "]");
    return out;
  }
  std::vector<std::pair<std::string, Field>> entries() const {
    requireMap();
    std::vector<std::pair<std::string, Field>> out;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      out.emplace_back(k, Field(kv.second, file_, join(k)));
    }
    return out;
  }
  std::string str() const {
    if (!node_.IsScalar()) fail("expected a scalar");
    return node_.as<std::string>();
  }
  /// Ids may be written as numbers (task 4, area 1) or strings.
  std::string id() const {
    const std::string s = str();
    if (s.empty()) fail("must not be empty");
    return s;
  }
  double number() const {
    if (!node_.IsScalar()) fail("expected a number");
    double v;
    try {
      v = node_.as<double>();
    } catch (const YAML::Exception&) {
      fail("'" + node_.as<std::string>() + "' is not a number");
    }
    if (!std::isfinite(v)) fail("must be finite");
    return v;
  }
  double positive() const {
    const double v = number();
    if (v <= 0.0) fail("must be > 0 (got " + std::to_string(v) + ")");
    return v;
  }
  double nonNegative() const {
    const double v = number();
    if (v < 0.0) fail("must be >= 0 (got " + std::to_string(v) + ")");
    return v;
  }
  int integer() const {
    const double v = number();
    if (v != std::floor(v)) fail("must be an integer");
    return static_cast<int>(v);
  }
  bool boolean() const {
    try {
      return node_.as<bool>();
    } catch (const YAML::Exception&) {
      fail("expected true or false");
    }
  }
  Eigen::VectorXd vector() const {
    const auto items = list();
    Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
    for (std::size_t i = 0; i < items.size(); ++i) v(static_cast<Eigen::Index>(i)) = items[i].number();
    return v;
  }
  Vec3 vec3() const {
    const Eigen::VectorXd v = vector();
    if (v.size() != 3) fail("expected 3 numbers [x, y, z], got " + std::to_string(v.size()));
    return v;
  }
  std::vector<std::string> strings() const {
    std::vector<std::string> out;
    for (const Field& f : list()) out.push_back(f.str());
    return out;
  }

 private:
  /// Throws the error at `where`'s line and column.
  [[noreturn]] void failAt(const YAML::Node& where, const std::string& key, const std::string& reason) const {
    int line = 0, column = 0;
    if (where.IsDefined()) {
      const YAML::Mark mark = where.Mark();
      if (!mark.is_null()) {
        line = mark.line + 1;
        column = mark.column + 1;
      }
    }
    throw DescriptionError(file_, key, reason, line, column);
  }
  void requireMap() const {
    if (!node_.IsMap()) fail("expected a mapping");
  }
  std::string join(const std::string& name) const { return key_.empty() ? name : key_ + "." + name; }

  YAML::Node node_;
  std::string file_;
  std::string key_;
};

/// Loads a YAML file whose document is a mapping; syntax errors become DescriptionError.
Field loadYamlFile(const std::string& path);

}  // namespace rossini_core
