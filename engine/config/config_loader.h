#pragma once
/// Config loader: reads a run configuration YAML file over the built-in paper defaults.
///
/// Every key is optional; the sections and field names are exactly those of config.h
/// (`kinect.horizontal_fov_deg`, `learning.hidden: [26]`, ...). Unknown sections or keys, wrong
/// types and values outside a physically sensible range are sar::Error "<file>:<line>: ...";
/// assets/config/paper.yaml spells out every field with its default.

#include <string>

#include "engine/config/config.h"
#include "engine/core/yaml_reader.h"

namespace sar {

/// Loads the config file at path; a missing, unreadable, empty or binary file throws sar::Error.
Config load_config(const std::string& path);
/// Parses config YAML text; source_name is used in messages and stored as Config::source.
Config parse_config(const std::string& yaml_text, const std::string& source_name);
/// Sets one field by its key path ("learning.gamma", "kinect.rgb.level") from `value`, with the
/// loader's range and checks; throws the value's located sar::InputError for an unknown path or a
/// bad value. Relations between fields (depth_min < depth_max, ...) are checked by
/// check_config_relations().
void apply_config_override(Config& config, const std::string& path, const YamlValue& value);
/// The loader's checks of relations between fields, located at `where` (e.g. "spec.yaml:12").
void check_config_relations(const Config& config, const std::string& where);
/// Every field of config as YAML that parse_config() reads back to the same values (numbers
/// with 17 significant digits), sections in the table's order, nested ones inside their parent.
std::string config_yaml(const Config& config);

}  // namespace sar
