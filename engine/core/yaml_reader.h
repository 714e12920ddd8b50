#pragma once
/// YamlValue: strict, located reading of YAML input over yaml-cpp, shared by the file loaders.
///
/// Every failure is a sar::Error "<file>:<line>: <label>: <message>" with a 1-based line; no
/// YAML::Exception leaves this module. Mappings are checked for duplicate and unknown keys,
/// scalars for their type (a quoted "1.5" is a string, not a number), numbers for NaN/inf and
/// for their range. A value's label names where it sits ("kinect.width", "tag 7: size").

#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "engine/core/error.h"

namespace sar {

/// An interval a number must lie in; either end may be open or unbounded.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();  ///< lower end
  double hi = std::numeric_limits<double>::infinity();   ///< upper end
  bool lo_open = false;                                  ///< excludes lo itself
  bool hi_open = false;                                  ///< excludes hi itself

  /// Any finite number.
  static constexpr Range any() { return {}; }
  /// x > 0.
  static constexpr Range positive() {
    return {0.0, std::numeric_limits<double>::infinity(), true, false};
  }
  /// x >= lo.
  static constexpr Range at_least(double lo) {
    return {lo, std::numeric_limits<double>::infinity(), false, false};
  }
  /// lo <= x <= hi.
  static constexpr Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  /// True when x lies in the range.
  bool contains(double x) const;
  /// The condition in words: "> 0", ">= 1", "in [0, 1)".
  std::string describe() const;
};

/// Shortest round-trip text of a number ("0.176", "1e+300").
std::string format_number(double x);

/// One node of a parsed YAML document with its file, 1-based line and label.
class YamlValue {
 public:
  /// Wraps a yaml-cpp node; parse_yaml() makes the root, the accessors make the children.
  YamlValue(YAML::Node node, std::string source, int line, std::string label, bool named = false);

  /// File name used in messages.
  const std::string& source() const { return source_; }
  /// 1-based line of the value (of its key, for a mapping's child).
  int line() const { return line_; }
  /// Where the value sits, e.g. "kinect.width" or "tag 7: size".
  const std::string& label() const { return label_; }
  /// A copy that calls itself `label` (e.g. "tag 7"); its children read "tag 7: size".
  YamlValue named(std::string label) const;
  /// The located error "<source>:<line>: <label>: <message>".
  InputError error(const std::string& message) const;
  /// Throws error(message).
  [[noreturn]] void fail(const std::string& message) const;

  /// True for an explicit null (`key:` with nothing after it, `~`, `null`).
  bool is_null() const { return node_.IsNull(); }
  /// True for a mapping.
  bool is_map() const { return node_.IsMap(); }
  /// True for a sequence.
  bool is_sequence() const { return node_.IsSequence(); }

  /// Requires a mapping with unique plain keys, each one of `allowed`.
  void expect_keys(std::initializer_list<std::string_view> allowed) const;
  /// The same, for a list of keys built at run time.
  void expect_keys(std::span<const std::string_view> allowed) const;
  /// The value of a key this mapping must have.
  YamlValue at(const std::string& key) const;
  /// The value of a key this mapping may have.
  std::optional<YamlValue> find(const std::string& key) const;
  /// The entries of a mapping with unique plain keys, in file order (keys not known in advance,
  /// e.g. config key paths).
  std::vector<std::pair<std::string, YamlValue>> entries() const;
  /// The items of a sequence (labelled "<label>[i]").
  std::vector<YamlValue> items() const;
  /// Like items(), but an absent key gives an empty list.
  std::vector<YamlValue> items_of(const std::string& key) const;

  /// A finite number inside `range`.
  double as_number(Range range = Range::any()) const;
  /// An integer inside `range`.
  int as_int(Range range = Range::any()) const;
  /// true or false.
  bool as_bool() const;
  /// Any scalar, as written.
  std::string as_string() const;
  /// The value as one line of flow-style YAML ("0.5", "[26, 26]", "\"high\"" stays high).
  std::string flow_text() const;
  /// A list of exactly `count` finite numbers inside `range`.
  std::vector<double> as_numbers(std::size_t count, Range range = Range::any()) const;

  /// Overwrites `out` with the key's number when the key is present.
  void read(const std::string& key, double& out, Range range = Range::any()) const;
  /// Overwrites `out` with the key's integer when the key is present.
  void read(const std::string& key, int& out, Range range = Range::any()) const;
  /// Overwrites `out` with the key's boolean when the key is present.
  void read(const std::string& key, bool& out) const;
  /// Overwrites `out` with the key's string when the key is present.
  void read(const std::string& key, std::string& out) const;

 private:
  void expect_map() const;
  [[noreturn]] void fail_range(const std::string& condition, const std::string& got) const;
  void expect_scalar(const char* expected) const;
  YamlValue child(const YAML::Node& key, const YAML::Node& value) const;
  std::string child_label(const std::string& key) const;

  YAML::Node node_;
  std::string source_;
  int line_ = 0;
  std::string label_;
  bool named_ = false;
};

/// Parses one YAML document; empty, comment-only, binary or multi-document text and syntax
/// errors throw located errors. The root's label is empty.
YamlValue parse_yaml(const std::string& text, const std::string& source_name);
/// The most read_text_file reads; the largest world or config file is a few kB.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{4} << 20;
/// Reads a whole file; a missing, unreadable or directory path, or a file longer than
/// kMaxTextFileBytes (/dev/zero), throws an Error naming it. `kind` names what the file should
/// be in that error ("world": "more than 4 MiB: not a world file").
std::string read_text_file(const std::string& path, std::string_view kind = "sar input");
/// Turns a yaml-cpp exception into a located sar::Error.
InputError yaml_error(const std::string& source_name, const YAML::Exception& e);

}  // namespace sar
