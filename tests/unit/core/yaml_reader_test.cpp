// The strict YAML reader: located messages, types, ranges, unknown and duplicate keys.
#include "engine/core/yaml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <utility>

#include <gtest/gtest.h>

#include "tests/support/error_message.h"

namespace sar {
namespace {

/// The message of the sar::Error that f throws ("" plus a failure when none).
template <class F>
std::string error_of(F&& f) {
  return test::error_message_of(std::forward<F>(f), "(a yaml_reader call)");
}

YamlValue doc(const std::string& text) { return parse_yaml(text, "t.yaml"); }

TEST(Range, DescribesItsCondition) {
  EXPECT_EQ(Range::positive().describe(), "> 0");
  EXPECT_EQ(Range::at_least(1).describe(), ">= 1");
  EXPECT_EQ(Range::closed(0, 1).describe(), "in [0, 1]");
  EXPECT_EQ((Range{0.0, 1.0, false, true}).describe(), "in [0, 1)");
  EXPECT_EQ(Range::any().describe(), "a finite number");
}

TEST(Range, HonoursOpenAndClosedEndsAndRejectsNonFinite) {
  EXPECT_FALSE(Range::positive().contains(0.0));
  EXPECT_TRUE(Range::positive().contains(1e-300));
  EXPECT_TRUE(Range::closed(0, 1).contains(1.0));
  EXPECT_FALSE((Range{0.0, 1.0, false, true}).contains(1.0));
  EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(Range::any().contains(std::numeric_limits<double>::infinity()));
}

TEST(YamlReader, FormatsNumbersShortest) {
  EXPECT_EQ(format_number(0.176), "0.176");
  EXPECT_EQ(format_number(5.0), "5");
  EXPECT_EQ(format_number(-10.4), "-10.4");
}

TEST(YamlReader, ReadsScalarsOfEachType) {
  const YamlValue d = doc("x: 1.5\nn: -3\nb: true\ns: hello\nl: [1, 2.5]\n");
  EXPECT_DOUBLE_EQ(d.at("x").as_number(), 1.5);
  EXPECT_EQ(d.at("n").as_int(), -3);
  EXPECT_DOUBLE_EQ(d.at("n").as_number(), -3.0);
  EXPECT_TRUE(d.at("b").as_bool());
  EXPECT_EQ(d.at("s").as_string(), "hello");
  EXPECT_EQ(d.at("l").as_numbers(2), (std::vector<double>{1.0, 2.5}));
}

TEST(YamlReader, GivesOneBasedLinesOfKeysAndItems) {
  const YamlValue d = doc("# header\na: 1\nlist:\n  - 10\n  - 20\nempty:\n");
  EXPECT_EQ(d.at("a").line(), 2);
  EXPECT_EQ(d.at("list").items()[1].line(), 5);
  EXPECT_EQ(d.at("empty").line(), 6);  // a null value is located at its key
  EXPECT_EQ(d.at("list").items()[1].label(), "list[1]");
}

TEST(YamlReader, ReadLeavesTheDefaultWhenTheKeyIsAbsent) {
  const YamlValue d = doc("a: 2\n");
  double a = 1.0, b = 1.0;
  d.read("a", a);
  d.read("b", b);
  EXPECT_DOUBLE_EQ(a, 2.0);
  EXPECT_DOUBLE_EQ(b, 1.0);
  EXPECT_TRUE(d.items_of("nothing").empty());
}

TEST(YamlReader, RejectsUnknownKeysListingTheExpectedOnes) {
  EXPECT_EQ(error_of([] {
              doc("a: 1\nfoo: 2\n").expect_keys({"a", "b", "c"});
            }),
            "t.yaml:2: unknown key 'foo' (expected one of: a, b, c)");
}

TEST(YamlReader, RejectsDuplicateKeys) {
  EXPECT_EQ(error_of([] {
              doc("a: 1\nb: 2\na: 3\n").expect_keys({"a", "b"});
            }),
            "t.yaml:3: duplicate key 'a' (first at line 1)");
  EXPECT_EQ(error_of([] { doc("a: 1\na: 3\n").find("a"); }),
            "t.yaml:2: duplicate key 'a' (first at line 1)");
}

TEST(YamlReader, RejectsNonScalarKeys) {
  EXPECT_EQ(error_of([] { doc("? [1, 2]\n: x\n").expect_keys({"a"}); }),
            "t.yaml:1: a key must be a plain name, got a sequence");
}

TEST(YamlReader, ReportsAMissingKeyAtItsMapping) {
  EXPECT_EQ(error_of([] { doc("outer:\n  inner: {a: 1}\n").at("outer").at("inner").at("b"); }),
            "t.yaml:2: outer.inner: missing key 'b'");
}

TEST(YamlReader, RejectsWrongTypes) {
  const YamlValue d = doc("seq: [1]\nmap: {a: 1}\nword: abc\nq: \"1.5\"\nf: 1.5\nyes: yes\nnul:\n");
  EXPECT_EQ(error_of([&] { d.at("seq").as_number(); }),
            "t.yaml:1: seq: expected a number, got a sequence");
  EXPECT_EQ(error_of([&] { d.at("map").items(); }),
            "t.yaml:2: map: expected a sequence, got a mapping");
  EXPECT_EQ(error_of([&] { d.at("word").as_number(); }),
            "t.yaml:3: word: expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { d.at("q").as_number(); }),
            "t.yaml:4: q: expected a number, got the string \"1.5\"");
  EXPECT_EQ(error_of([&] { d.at("f").as_int(); }), "t.yaml:5: f: expected an integer, got '1.5'");
  EXPECT_EQ(error_of([&] { d.at("yes").as_bool(); }),
            "t.yaml:6: yes: expected true or false, got 'yes'");
  EXPECT_EQ(error_of([&] { d.at("nul").as_string(); }),
            "t.yaml:7: nul: expected a string, got null");
  EXPECT_EQ(error_of([&] { d.at("word").at("x"); }),
            "t.yaml:3: word: expected a mapping, got 'abc'");
}

TEST(YamlReader, RejectsNaNInfinityAndOverflow) {
  const YamlValue d = doc("a: .nan\nb: .inf\nc: -.Inf\nd: 1e999\ne: 99999999999\n");
  EXPECT_EQ(error_of([&] { d.at("a").as_number(); }),
            "t.yaml:1: a must be a finite number, got '.nan'");
  EXPECT_EQ(error_of([&] { d.at("b").as_number(); }),
            "t.yaml:2: b must be a finite number, got '.inf'");
  EXPECT_EQ(error_of([&] { d.at("c").as_number(); }),
            "t.yaml:3: c must be a finite number, got '-.Inf'");
  EXPECT_EQ(error_of([&] { d.at("d").as_number(); }),
            "t.yaml:4: d: expected a number, got '1e999'");
  EXPECT_EQ(error_of([&] { d.at("e").as_int(); }),
            "t.yaml:5: e: expected an integer, got '99999999999'");
}

TEST(YamlReader, ChecksRanges) {
  const YamlValue d = doc("g: 1.5\nn: 0\nl: [0.5, -1]\n");
  EXPECT_EQ(error_of([&] {
              d.at("g").as_number(Range{0.0, 1.0, false, true});
            }),
            "t.yaml:1: g must be in [0, 1), got 1.5");
  EXPECT_EQ(error_of([&] { d.at("n").as_int(Range::at_least(1)); }),
            "t.yaml:2: n must be >= 1, got 0");
  EXPECT_EQ(error_of([&] { d.at("l").as_numbers(2, Range::closed(0, 1)); }),
            "t.yaml:3: l[1] must be in [0, 1], got -1");
  EXPECT_EQ(error_of([&] { d.at("l").as_numbers(3); }),
            "t.yaml:3: l: expected a list of 3 numbers, got 2 items");
}

TEST(YamlReader, NamedValuesPrefixTheirChildren) {
  const YamlValue item = doc("tags:\n  - {id: 7, size: -1}\n").at("tags").items()[0].named("tag 7");
  EXPECT_EQ(error_of([&] { item.at("size").as_number(Range::positive()); }),
            "t.yaml:2: tag 7: size must be > 0, got -1");
  EXPECT_EQ(error_of([&] { item.fail("off its surface"); }), "t.yaml:2: tag 7: off its surface");
}

TEST(YamlReader, RejectsEmptyAndCommentOnlyText) {
  EXPECT_EQ(error_of([] { doc(""); }), "t.yaml: empty file");
  EXPECT_EQ(error_of([] { doc("  \n\n"); }), "t.yaml: empty file");
  EXPECT_EQ(error_of([] { doc("# just\n# comments\n"); }),
            "t.yaml: empty file (nothing but comments)");
}

TEST(YamlReader, PassesAnExplicitlyEmptyDocumentOnAsNull) {
  const YamlValue d = doc("---\n");
  EXPECT_TRUE(d.is_null());
  EXPECT_EQ(error_of([&] { d.expect_keys({"a"}); }), "t.yaml:1: expected a mapping, got null");
}

TEST(YamlReader, RejectsBinaryAndInvalidUtf8) {
  EXPECT_EQ(error_of([] { doc(std::string("a: 1\nb: \0", 10)); }),
            "t.yaml:2: not a text file (binary byte at offset 8)");
  EXPECT_EQ(error_of([] { doc("a: \xff\xfe"); }),
            "t.yaml:1: not a text file (binary byte at offset 3)");
  EXPECT_NO_THROW(doc("name: caf\xc3\xa9\n"));
}

TEST(YamlReader, RejectsSyntaxErrorsWithTheirLine) {
  EXPECT_EQ(error_of([] { doc("a: 1\nb: [1, 2\nc: 3\n"); }),
            "t.yaml:3: YAML error: end of sequence flow not found");
  EXPECT_EQ(error_of([] { doc("a: b: c\n"); }), "t.yaml:1: YAML error: illegal map value");
}

TEST(YamlReader, RejectsASecondDocument) {
  EXPECT_EQ(error_of([] { doc("a: 1\n---\nb: 2\n"); }),
            "t.yaml:3: unexpected second YAML document (a '---' line, or bad indentation)");
}

TEST(YamlReader, RejectsAStrayCommaInsteadOfLoopingForever) {
  // yaml-cpp 0.7's LoadAll() loops forever on these, allocating as it goes (found by config_fuzz).
  EXPECT_EQ(error_of([] { doc(","); }), "t.yaml:1: YAML error: unexpected ','");
  EXPECT_EQ(error_of([] { doc("# a comment\n,\nboot: 1\n"); }),
            "t.yaml:2: YAML error: unexpected ','");
  EXPECT_EQ(error_of([] { doc("[a], b\n"); }), "t.yaml:1: YAML error: unexpected ','");
}

TEST(YamlReader, ConvertsYamlCppExceptions) {
  try {
    YAML::Load("x: 1")["x"].as<std::vector<int>>();
    FAIL() << "yaml-cpp accepted a scalar as a list";
  } catch (const YAML::Exception& e) {
    EXPECT_EQ(std::string(yaml_error("f.yaml", e).what()), "f.yaml:1: YAML error: bad conversion");
  }
}

TEST(YamlReader, ReadsTextFilesAndNamesMissingOnes) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "sar_yaml_reader";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "a.yaml").string();
  std::ofstream(path) << "a: 1\n";
  EXPECT_EQ(read_text_file(path), "a: 1\n");
  EXPECT_EQ(error_of([&] { read_text_file(path + ".missing"); }), path + ".missing: no such file");
  EXPECT_EQ(error_of([&] { read_text_file(dir.string()); }),
            dir.string() + ": is a directory, not a sar input file");
}

TEST(YamlReader, RefusesAnEndlessDeviceWithoutReadingIt) {
  EXPECT_EQ(error_of([] { read_text_file("/dev/zero", "world"); }),
            "/dev/zero: is not a regular file (a character device): give a world file");
}

TEST(YamlReader, ReadsAFileOfExactlyTheCapAndRefusesOneByteMore) {
  const auto dir = std::filesystem::path(testing::TempDir()) / "sar_yaml_reader_cap";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "big.yaml").string();
  std::ofstream(path) << std::string(kMaxTextFileBytes, '#');
  EXPECT_EQ(read_text_file(path).size(), kMaxTextFileBytes);
  std::ofstream(path, std::ios::app) << '#';
  EXPECT_EQ(error_of([&] { read_text_file(path, "config"); }),
            path + ": more than 4 MiB: not a config file");
}

}  // namespace
}  // namespace sar
