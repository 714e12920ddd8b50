// The field table: it lists every member of every section once, the loader reads each of them
// and canonical_text covers each one not marked unhashed.
#include "engine/config/config_fields.h"

#include <set>
#include <string>
#include <type_traits>
#include <variant>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "engine/config/config_hash.h"
#include "engine/config/config_loader.h"
#include "engine/core/aggregate_fields.h"

namespace sar {
namespace {

const std::string kEveryField = std::string(SAR_SOURCE_DIR) + "/tests/unit/config/every_field.yaml";

std::string path_of(std::string_view section, std::string_view key) {
  return std::string(section) + "." + std::string(key);
}

/// Calls f(path, field, section table) for every field of the table.
template <class F>
void for_each_field(F&& f) {
  for_each_config_section([&](const auto& table) {
    for (const auto& field : table.fields) f(path_of(table.name, field.key), field, table);
  });
}

/// True when the field holds the same value in a and b.
template <class Table, class Field>
bool same_value(const Table& table, const Field& field, const Config& a, const Config& b) {
  return std::visit([&](auto m) { return a.*table.member.*m == b.*table.member.*m; }, field.member);
}

TEST(ConfigFields, EachSectionTableListsEveryMemberOfItsStructOnce) {
  for_each_config_section([](const auto& table) {
    using Section = std::remove_cvref_t<decltype(Config{}.*table.member)>;
    EXPECT_EQ(table.fields.size(), aggregate_field_count<Section>()) << table.name;
    for (std::size_t i = 0; i < table.fields.size(); ++i)
      for (std::size_t j = i + 1; j < table.fields.size(); ++j) {
        EXPECT_NE(table.fields[i].key, table.fields[j].key) << table.name;
        EXPECT_FALSE(table.fields[i].member == table.fields[j].member)
            << table.name << ": " << table.fields[i].key << " and " << table.fields[j].key
            << " name the same member";
      }
  });
}

TEST(ConfigFields, ThereIsOneSectionPerMemberOfConfigBesidesSource) {
  std::set<std::string_view> names;
  for_each_config_section([&](const auto& table) { names.insert(table.name); });
  EXPECT_EQ(names.size() + 1, aggregate_field_count<Config>());
}

/// The node of a section, a dotted name ("kinect.rgb") walked down from the file's root.
YAML::Node section_node(const YAML::Node& root, std::string_view name) {
  YAML::Node at = YAML::Clone(root);
  std::size_t from = 0;
  while (true) {
    const auto dot = name.find('.', from);
    const YAML::Node next = at[std::string(name.substr(from, dot - from))];
    if (!next || dot == std::string_view::npos) return next;
    at.reset(next);  // rebinds at (assigning would write into the tree)
    from = dot + 1;
  }
}

TEST(ConfigFields, TheLoaderReadsEveryField) {
  const YAML::Node file = YAML::LoadFile(kEveryField);
  const Config loaded = load_config(kEveryField);
  const Config defaults;
  for_each_field([&](const std::string& path, const auto& field, const auto& table) {
    ASSERT_TRUE(section_node(file, table.name)[std::string(field.key)])
        << path << " is missing from " << kEveryField;
    // tag36h11 is the only family the loader accepts, and 5 the only exploration grid (the
    // state's layout); both are the defaults.
    if (path == "detector.family" || path == "mapping.grid_cells") return;
    EXPECT_FALSE(same_value(table, field, loaded, defaults))
        << path << " was given another value, but loaded as its default";
  });
}

TEST(ConfigFields, CanonicalTextCoversEveryFieldNotMarkedUnhashed) {
  const Config loaded = load_config(kEveryField);
  const Config defaults;
  std::string text = "\n";  // each line, the first too, then follows a newline
  text += canonical_text(defaults);
  for_each_field([&](const std::string& path, const auto& field, const auto& table) {
    // A field added later is left out at its default (so old checkpoints' hashes hold).
    const bool listed = text.find("\n" + path + "=") != std::string::npos;
    EXPECT_EQ(listed, field.hashed() && field.hashed_at_default) << path;
    if (path == "detector.family" || path == "mapping.grid_cells") return;
    Config changed = defaults;
    std::visit([&](auto m) { changed.*table.member.*m = loaded.*table.member.*m; }, field.member);
    EXPECT_EQ(config_hash(changed) != config_hash(defaults), field.hashed()) << path;
  });
}

TEST(ConfigFields, OnlyTheDetectorThreadCountIsUnhashedAndItSaysWhy) {
  std::set<std::string> unhashed;
  for_each_field([&](const std::string& path, const auto& field, const auto&) {
    if (field.hashed()) return;
    unhashed.insert(path);
    EXPECT_GT(field.unhashed_because.size(), 20U) << path;
  });
  EXPECT_EQ(unhashed, std::set<std::string>{"detector.threads"});
}

}  // namespace
}  // namespace sar
