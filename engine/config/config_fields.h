#pragma once
/// The table of every field of Config: section, key, member, accepted range, whether it is hashed.
///
/// The config loader (which keys a section allows, how each is read and checked) and
/// canonical_text (what config_hash covers) both walk this one table, so a field added to
/// config.h is declared here once; config_fields.cpp refuses to compile while a section struct
/// has more members than its table has entries.

#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <variant>
#include <vector>

#include "engine/config/config.h"
#include "engine/core/yaml_reader.h"

namespace sar {

/// A field of section struct S: which member it is, by kind of value.
template <class S>
using FieldMember =
    std::variant<double S::*, int S::*, bool S::*, std::string S::*, std::vector<int> S::*>;

/// A check beyond the range, run on a section right after the field is read from `value`.
template <class S>
using FieldCheck = void (*)(const YamlValue& value, const S& section);

/// Why config_hash leaves a field out (a field that cannot change any result).
struct Unhashed {
  std::string_view because;  ///< the reason, for whoever reads the table
};

/// A field added after checkpoints were written: config_hash covers it only when it differs from
/// its default, so the hash of every config that leaves it at the default stays what it was and
/// those checkpoints still load.
struct AddedLater {
  std::string_view version;  ///< when it came, for whoever reads the table
};

/// One key of a section. A list of integers applies `range` to each item.
template <class S>
struct ConfigField {
  /// A hashed field, read within `range`, then checked by `check` when there is one.
  constexpr ConfigField(std::string_view name, FieldMember<S> where, Range accepted = Range::any(),
                        FieldCheck<S> then = nullptr)
      : key(name), member(where), range(accepted), check(then) {}
  /// A field config_hash leaves out, for the reason given.
  constexpr ConfigField(std::string_view name, FieldMember<S> where, Range accepted, Unhashed why)
      : key(name), member(where), range(accepted), unhashed_because(why.because) {}
  /// A field hashed only when it differs from its default.
  constexpr ConfigField(std::string_view name, FieldMember<S> where, Range accepted, AddedLater)
      : key(name), member(where), range(accepted), hashed_at_default(false) {}
  /// A field hashed only when it differs from its default, checked by `check` after reading.
  constexpr ConfigField(std::string_view name, FieldMember<S> where, Range accepted,
                        FieldCheck<S> then, AddedLater)
      : key(name), member(where), range(accepted), check(then), hashed_at_default(false) {}

  std::string_view key;               ///< the YAML key, also the name in canonical_text
  FieldMember<S> member;              ///< where the value lives in the section struct
  Range range;                        ///< what the loader accepts (numbers only)
  FieldCheck<S> check = nullptr;      ///< special handling beyond the range, or none
  std::string_view unhashed_because;  ///< why config_hash leaves the field out; "" = hashed
  bool hashed_at_default = true;      ///< false: left out of the hash while at its default

  /// True when canonical_text (and so config_hash) covers the field.
  constexpr bool hashed() const { return unhashed_because.empty(); }
};

/// One section of Config ("kinect") with its fields, in file and canonical_text order. A dotted
/// name ("kinect.rgb") is a map under its parent section's key.
template <class S>
struct ConfigSection {
  std::string_view name;                   ///< the YAML section, prefix in canonical_text
  S Config::*member;                       ///< where the section lives in Config
  std::span<const ConfigField<S>> fields;  ///< every member of S, once
};

/// Every section of Config, in the order of the file, the loader and canonical_text.
using ConfigSections =
    std::tuple<ConfigSection<RobotConfig>, ConfigSection<KinectConfig>,
               ConfigSection<KinectRgbConfig>, ConfigSection<ScanConfig>,
               ConfigSection<DetectorConfig>, ConfigSection<DetectionConfig>,
               ConfigSection<LearningConfig>, ConfigSection<EpisodeConfig>,
               ConfigSection<MappingConfig>, ConfigSection<SimConfig>, ConfigSection<RewardConfig>,
               ConfigSection<FrontierConfig>, ConfigSection<SearcherConfig>>;

/// The table (config_fields.cpp).
const ConfigSections& config_sections();

/// Calls f(section) for each section of config_sections(), in order.
template <class F>
void for_each_config_section(F&& f) {
  std::apply([&](const auto&... section) { (f(section), ...); }, config_sections());
}

}  // namespace sar
