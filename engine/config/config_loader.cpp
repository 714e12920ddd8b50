#include "engine/config/config_loader.h"

#include <cstdio>
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "engine/config/config_fields.h"
#include "engine/core/error.h"
#include "engine/core/resource_limits.h"
#include "engine/core/yaml_reader.h"

namespace sar {
namespace {

/// The value at a dotted path ("kinect.height") when the file gives it.
std::optional<YamlValue> lookup(const YamlValue& root, const std::string& path) {
  const auto dot = path.find('.');
  const auto section = root.find(path.substr(0, dot));
  if (!section) return std::nullopt;
  return section->find(path.substr(dot + 1));
}

/// Fails when a relation between two fields does not hold, located at whichever of them the
/// file gives (the second when both are given).
void require(bool ok, const YamlValue& root, const std::string& a, const std::string& b,
             const std::string& message) {
  if (ok) return;
  auto at = lookup(root, b);
  if (!at) at = lookup(root, a);
  throw input_error(root.source(), at ? at->line() : 0, message);
}

std::string num(double x) { return format_number(x); }

/// Layer sizes as "[a, b, c]", or "[a, b, c, ... (40 layers)]" for a long list.
std::string describe_layers_of(const std::vector<int>& sizes) {
  std::string out = "[";
  for (std::size_t i = 0; i < sizes.size() && i < 4; ++i)
    out += (i ? ", " : "") + std::to_string(sizes[i]);
  if (sizes.size() > 4) out += ", ... (" + std::to_string(sizes.size()) + " layers)";
  return out + "]";
}

/// One value of a field's kind; a list applies the range to each item.
void read_value(const YamlValue& v, Range range, double& out) { out = v.as_number(range); }
void read_value(const YamlValue& v, Range range, int& out) { out = v.as_int(range); }
void read_value(const YamlValue& v, Range, bool& out) { out = v.as_bool(); }
void read_value(const YamlValue& v, Range, std::string& out) { out = v.as_string(); }
void read_value(const YamlValue& v, Range range, std::vector<int>& out) {
  out.clear();
  for (const YamlValue& item : v.items()) out.push_back(item.as_int(range));
}

/// The names of the sections nested in `parent` ("rgb" of "kinect.rgb"); of the top-level
/// sections for "".
std::vector<std::string_view> child_sections(std::string_view parent) {
  std::vector<std::string_view> out;
  for_each_config_section([&](const auto& table) {
    const std::string_view name = table.name;
    const auto dot = name.rfind('.');
    const std::string_view up = dot == std::string_view::npos ? "" : name.substr(0, dot);
    if (up == parent) out.push_back(dot == std::string_view::npos ? name : name.substr(dot + 1));
  });
  return out;
}

/// The map of a section, dotted names walked from `at`; none when the file leaves it out.
/// (Recursive: assigning a YamlValue would assign yaml-cpp's node, in the tree, not rebind it.)
std::optional<YamlValue> find_section(const YamlValue& at, std::string_view name) {
  const auto dot = name.find('.');
  const auto next = at.find(std::string(name.substr(0, dot)));
  if (!next || dot == std::string_view::npos) return next;
  return find_section(*next, name.substr(dot + 1));
}

/// Reads the keys a section gives, in the table's order, over the defaults in `out`.
template <class S>
void read_section(const YamlValue& s, const ConfigSection<S>& table, S& out) {
  std::vector<std::string_view> keys;
  for (const ConfigField<S>& field : table.fields) keys.push_back(field.key);
  for (const std::string_view child : child_sections(table.name)) keys.push_back(child);
  s.expect_keys(keys);
  for (const ConfigField<S>& field : table.fields) {
    const auto value = s.find(std::string(field.key));
    if (!value) continue;
    std::visit([&](auto member) { read_value(*value, field.range, out.*member); }, field.member);
    if (field.check != nullptr) field.check(*value, out);
  }
}

Config parse(const std::string& text, const std::string& source) {
  const YamlValue root = parse_yaml(text, source);
  root.expect_keys(child_sections(""));
  Config c;
  c.source = source;
  for_each_config_section([&](const auto& table) {
    if (const auto s = find_section(root, table.name)) read_section(*s, table, c.*table.member);
  });

  const KinectConfig& k = c.kinect;
  require(k.depth_min < k.depth_max, root, "kinect.depth_min", "kinect.depth_max",
          "kinect.depth_min (" + num(k.depth_min) + ") must be < kinect.depth_max (" +
              num(k.depth_max) + ")");
  const ScanConfig& sc = c.scan;
  require(sc.range_min < sc.range_max, root, "scan.range_min", "scan.range_max",
          "scan.range_min (" + num(sc.range_min) + ") must be < scan.range_max (" +
              num(sc.range_max) + ")");
  require(sc.scan_height <= k.height, root, "kinect.height", "scan.scan_height",
          "scan.scan_height (" + std::to_string(sc.scan_height) + ") must be <= kinect.height (" +
              std::to_string(k.height) + ")");
  require(sc.sectors <= k.width, root, "kinect.width", "scan.sectors",
          "scan.sectors (" + std::to_string(sc.sectors) + ") must be <= kinect.width (" +
              std::to_string(k.width) + "), one beam per image column");
  const LearningConfig& l = c.learning;
  require(l.tau_min <= l.tau_max, root, "learning.tau_max", "learning.tau_min",
          "learning.tau_min (" + num(l.tau_min) + ") must be <= learning.tau_max (" +
              num(l.tau_max) + ")");
  const std::int64_t parameters = network_parameters_for(q_network_layers(l));
  require(parameters > 0 && parameters <= kMaxNetworkParameters, root, "learning.tag_inputs",
          "learning.hidden",
          "learning.hidden " + describe_layers_of(l.hidden) + " makes a network of " +
              (parameters > 0 ? with_commas(parameters) : std::string("over 2^63")) +
              " parameters; the most sar trains is " + with_commas(kMaxNetworkParameters));
  require(c.sim.max_step <= c.sim.control_period, root, "sim.control_period", "sim.max_step",
          "sim.max_step (" + num(c.sim.max_step) + ") must be <= sim.control_period (" +
              num(c.sim.control_period) + ")");
  return c;
}

}  // namespace

Config parse_config(const std::string& yaml_text, const std::string& source_name) {
  try {
    return parse(yaml_text, source_name);
  } catch (const YAML::Exception& e) {
    throw yaml_error(source_name, e);
  }
}

namespace {

std::string yaml_value(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string yaml_value(int v) { return std::to_string(v); }
std::string yaml_value(bool v) { return v ? "true" : "false"; }
std::string yaml_value(const std::string& v) {
  std::string out = "\"";
  for (const char ch : v) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch;
  }
  return out + "\"";
}
std::string yaml_value(const std::vector<int>& v) {
  std::string out = "[";
  for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + std::to_string(v[i]);
  return out + "]";
}

/// Appends one section's fields at `indent`, then its nested sections.
void append_section(const Config& c, std::string_view name, const std::string& indent,
                    std::string& out) {
  for_each_config_section([&](const auto& table) {
    if (table.name != name) return;
    const auto& section = c.*table.member;
    for (const auto& field : table.fields)
      std::visit(
          [&](auto member) {
            out += indent + std::string(field.key) + ": " + yaml_value(section.*member) + "\n";
          },
          field.member);
  });
  for (const std::string_view child : child_sections(name)) {
    out += indent + std::string(child) + ":\n";
    append_section(c, std::string(name) + "." + std::string(child), indent + "  ", out);
  }
}

}  // namespace

std::string config_yaml(const Config& config) {
  std::string out;
  for (const std::string_view top : child_sections("")) {
    out += std::string(top) + ":\n";
    append_section(config, top, "  ", out);
  }
  return out;
}

void apply_config_override(Config& config, const std::string& path, const YamlValue& value) {
  bool done = false;
  std::vector<std::string> known;
  for_each_config_section([&](const auto& table) {
    for (const auto& field : table.fields) {
      const std::string key = std::string(table.name) + "." + std::string(field.key);
      known.push_back(key);
      if (done || key != path) continue;
      auto& section = config.*table.member;
      auto copy = section;
      std::visit([&](auto member) { read_value(value, field.range, copy.*member); }, field.member);
      if (field.check != nullptr) field.check(value, copy);
      section = copy;
      done = true;
    }
  });
  if (!done) {
    // The nearest names: those of the same section.
    const std::string section = path.substr(0, path.rfind('.'));
    std::string same;
    for (const std::string& k : known)
      if (k.rfind(section + ".", 0) == 0 && k.find('.', section.size() + 1) == std::string::npos)
        same += (same.empty() ? "" : ", ") + k.substr(section.size() + 1);
    value.fail("'" + path + "' is not a config field" +
               (same.empty() ? "" : " (" + section + " has: " + same + ")"));
  }
}

void check_config_relations(const Config& config, const std::string& where) {
  // The loader's own checks, run on the config written out and read back.
  try {
    parse_config(config_yaml(config), where);
  } catch (const InputError& e) {
    // Keep the message, drop the line of the written-out text.
    std::string m = e.what();
    const auto colon = m.find(": ", where.size());
    throw InputError(where + ": " + (colon == std::string::npos ? m : m.substr(colon + 2)));
  }
}

Config load_config(const std::string& path) {
  return parse_config(read_text_file(path, "config"), path);
}

}  // namespace sar
