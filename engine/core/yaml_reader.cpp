#include "engine/core/yaml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include "engine/core/bounded_read.h"

namespace sar {
namespace {

/// How a node looks, for "expected X, got Y" messages.
std::string describe(const YAML::Node& node) {
  if (node.IsNull()) return "null";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a mapping";
  std::string text = node.Scalar();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  // yaml-cpp tags quoted scalars "!" and plain ones "?".
  if (node.Tag() == "!") return "the string \"" + text + "\"";
  return "'" + text + "'";
}

int line_of(const YAML::Node& node) { return node.Mark().line + 1; }

int line_at(const std::string& text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(),
                                         text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

/// Byte offset of the first byte that cannot be in a YAML text (C0 control, DEL, bad UTF-8).
std::optional<std::size_t> first_non_text_byte(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x80) {
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f) return i;
      ++i;
      continue;
    }
    const std::size_t len = c >= 0xf0 && c < 0xf5 ? 4 : c >= 0xe0 ? 3 : c >= 0xc2 ? 2 : 0;
    if (len == 0 || (c >= 0xf0 && len != 4) || i + len > text.size()) return i;
    for (std::size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(text[i + k]) & 0xc0) != 0x80) return i;
    i += len;
  }
  return std::nullopt;
}

/// Where each document of a YAML text starts (the mark of its root node), for at most three
/// documents. yaml-cpp 0.7's LoadAll() never returns on text whose top level holds a token no rule
/// consumes, such as a stray ',' (jbeder/yaml-cpp#1040; fixed upstream by #1319, after 0.8.0):
/// its parser reports a null document at that token again and again, allocating each one.
/// Counting the documents here, and stopping at one that starts where the previous one did,
/// avoids that loop (config_fuzz found it: tests/fuzz/regressions/config).
class DocumentStarts : public YAML::EventHandler {
 public:
  /// Documents the parser has started.
  int documents() const { return documents_; }
  /// The root mark of each document parsed so far.
  const std::vector<YAML::Mark>& roots() const { return roots_; }
  /// True once a document has started at the same place as the previous one: the stuck parser.
  bool stuck() const {
    const std::size_t n = roots_.size();
    return n >= 2 && roots_[n - 1].pos == roots_[n - 2].pos;
  }

  void OnDocumentStart(const YAML::Mark&) override {
    ++documents_;
    fresh_ = true;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark);
  }
  void OnMapEnd() override {}

 private:
  void node(const YAML::Mark& mark) {
    if (fresh_) roots_.push_back(mark);
    fresh_ = false;
  }

  std::vector<YAML::Mark> roots_;
  int documents_ = 0;
  bool fresh_ = false;
};

}  // namespace

bool Range::contains(double x) const {
  return std::isfinite(x) && (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
}

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " +
           format_number(hi) + (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + format_number(hi);
  return "a finite number";
}

std::string format_number(double x) {
  char buf[64];
  // Whole numbers print whole (100000, not the shortest form 1e+05); others round-trip exactly.
  if (std::isfinite(x) && x == std::trunc(x) && std::abs(x) < 1e15)
    return std::to_string(static_cast<long long>(x));
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

YamlValue::YamlValue(YAML::Node node, std::string source, int line, std::string label, bool named)
    : node_(std::move(node)),
      source_(std::move(source)),
      line_(line),
      label_(std::move(label)),
      named_(named) {}

YamlValue YamlValue::named(std::string label) const {
  return YamlValue(node_, source_, line_, std::move(label), true);
}

InputError YamlValue::error(const std::string& message) const {
  return input_error(source_, line_, label_.empty() ? message : label_ + ": " + message);
}

void YamlValue::fail(const std::string& message) const { throw error(message); }

void YamlValue::fail_range(const std::string& condition, const std::string& got) const {
  // "tag 7: size must be > 0, got -0.5" reads better than "tag 7: size: must be ...".
  throw input_error(source_, line_,
                    (label_.empty() ? "value" : label_) + " must be " + condition + ", got " + got);
}

void YamlValue::expect_map() const {
  if (!node_.IsMap()) fail("expected a mapping, got " + describe(node_));
}

void YamlValue::expect_scalar(const char* expected) const {
  if (!node_.IsScalar()) fail(std::string("expected ") + expected + ", got " + describe(node_));
}

std::string YamlValue::child_label(const std::string& key) const {
  if (label_.empty()) return key;
  return label_ + (named_ ? ": " : ".") + key;
}

YamlValue YamlValue::child(const YAML::Node& key, const YAML::Node& value) const {
  // A null value's mark points past its key, so a child is located at its key.
  return YamlValue(value, source_, line_of(key), child_label(key.Scalar()));
}

void YamlValue::expect_keys(std::initializer_list<std::string_view> allowed) const {
  expect_keys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
}

void YamlValue::expect_keys(std::span<const std::string_view> allowed) const {
  expect_map();
  std::vector<std::pair<std::string, int>> seen;
  for (const auto& kv : node_) {
    const YamlValue key(kv.first, source_, line_of(kv.first), label_, named_);
    if (!kv.first.IsScalar()) key.fail("a key must be a plain name, got " + describe(kv.first));
    const std::string& name = kv.first.Scalar();
    for (const auto& [other, other_line] : seen)
      if (other == name)
        key.fail("duplicate key '" + name + "' (first at line " + std::to_string(other_line) + ")");
    bool known = false;
    for (const std::string_view a : allowed) known = known || a == name;
    if (!known) {
      std::string list;
      for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      key.fail("unknown key '" + name + "' (expected one of: " + list + ")");
    }
    seen.emplace_back(name, key.line());
  }
}

std::string YamlValue::flow_text() const {
  YAML::Emitter out;
  out << YAML::Flow << node_;
  return out.c_str();
}

std::vector<std::pair<std::string, YamlValue>> YamlValue::entries() const {
  expect_map();
  std::vector<std::pair<std::string, YamlValue>> out;
  for (const auto& kv : node_) {
    const YamlValue key(kv.first, source_, line_of(kv.first), label_, named_);
    if (!kv.first.IsScalar()) key.fail("a key must be a plain name");
    for (const auto& [name, value] : out)
      if (name == kv.first.Scalar())
        key.fail("duplicate key '" + name + "' (first at line " + std::to_string(value.line()) +
                 ")");
    out.emplace_back(kv.first.Scalar(), child(kv.first, kv.second));
  }
  return out;
}

std::optional<YamlValue> YamlValue::find(const std::string& key) const {
  expect_map();
  std::optional<YamlValue> found;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar() || kv.first.Scalar() != key) continue;
    if (found)
      YamlValue(kv.first, source_, line_of(kv.first), label_, named_)
          .fail("duplicate key '" + key + "' (first at line " + std::to_string(found->line()) +
                ")");
    found = child(kv.first, kv.second);
  }
  return found;
}

YamlValue YamlValue::at(const std::string& key) const {
  auto value = find(key);
  if (!value) fail("missing key '" + key + "'");
  return *value;
}

std::vector<YamlValue> YamlValue::items() const {
  if (!node_.IsSequence()) fail("expected a sequence, got " + describe(node_));
  std::vector<YamlValue> out;
  std::size_t i = 0;
  for (const auto& item : node_) {
    const int line = item.IsNull() ? line_ : line_of(item);
    out.emplace_back(item, source_, line, label_ + "[" + std::to_string(i++) + "]");
  }
  return out;
}

std::vector<YamlValue> YamlValue::items_of(const std::string& key) const {
  const auto value = find(key);
  return value ? value->items() : std::vector<YamlValue>{};
}

double YamlValue::as_number(Range range) const {
  expect_scalar("a number");
  double x = 0.0;
  if (node_.Tag() == "!" || !YAML::convert<double>::decode(node_, x))
    fail("expected a number, got " + describe(node_));
  if (!std::isfinite(x)) fail_range("a finite number", describe(node_));
  if (!range.contains(x)) fail_range(range.describe(), format_number(x));
  return x;
}

int YamlValue::as_int(Range range) const {
  expect_scalar("an integer");
  long long x = 0;
  if (node_.Tag() == "!" || !YAML::convert<long long>::decode(node_, x) ||
      x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max())
    fail("expected an integer, got " + describe(node_));
  if (!range.contains(static_cast<double>(x))) fail_range(range.describe(), std::to_string(x));
  return static_cast<int>(x);
}

bool YamlValue::as_bool() const {
  expect_scalar("true or false");
  const std::string& s = node_.Scalar();
  if (node_.Tag() != "!") {
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail("expected true or false, got " + describe(node_));
}

std::string YamlValue::as_string() const {
  expect_scalar("a string");
  return node_.Scalar();
}

std::vector<double> YamlValue::as_numbers(std::size_t count, Range range) const {
  if (!node_.IsSequence() || node_.size() != count)
    fail("expected a list of " + std::to_string(count) + " numbers, got " +
         (node_.IsSequence() ? std::to_string(node_.size()) + " items" : describe(node_)));
  std::vector<double> out;
  for (const YamlValue& item : items()) out.push_back(item.as_number(range));
  return out;
}

void YamlValue::read(const std::string& key, double& out, Range range) const {
  if (const auto v = find(key)) out = v->as_number(range);
}

void YamlValue::read(const std::string& key, int& out, Range range) const {
  if (const auto v = find(key)) out = v->as_int(range);
}

void YamlValue::read(const std::string& key, bool& out) const {
  if (const auto v = find(key)) out = v->as_bool();
}

void YamlValue::read(const std::string& key, std::string& out) const {
  if (const auto v = find(key)) out = v->as_string();
}

YamlValue parse_yaml(const std::string& text, const std::string& source_name) {
  if (const auto bad = first_non_text_byte(text))
    throw input_error(source_name, line_at(text, *bad),
                      "not a text file (binary byte at offset " + std::to_string(*bad) + ")");
  DocumentStarts starts;
  YAML::Node root;
  try {
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    while (starts.documents() < 3 && !starts.stuck() && parser.HandleNextDocument(starts)) continue;
    if (!starts.stuck() && starts.roots().size() == 1) root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw yaml_error(source_name, e);
  }
  const std::vector<YAML::Mark>& roots = starts.roots();
  if (starts.stuck()) {
    const YAML::Mark& at = roots.back();
    std::size_t begin = std::min(static_cast<std::size_t>(std::max(at.pos, 0)), text.size()),
                end = begin + 1;
    while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xc0) == 0x80)
      ++end;  // UTF-8
    throw input_error(source_name, at.line + 1,
                      "YAML error: unexpected '" + text.substr(begin, end - begin) + "'");
  }
  // yaml-cpp gives no document at all for blank or comment-only text.
  if (roots.empty())
    throw input_error(source_name, 0,
                      text.find_first_not_of(" \t\r\n") == std::string::npos
                          ? "empty file"
                          : "empty file (nothing but comments)");
  if (roots.size() > 1)
    throw input_error(source_name, roots[1].line + 1,
                      "unexpected second YAML document (a '---' line, or bad indentation)");
  // A null document's mark lies past its end: keep the line inside the file.
  const int last_line = line_at(text, text.size() - (text.back() == '\n' ? 1 : 0));
  return YamlValue(root, source_name, std::min(line_of(root), last_line), "");
}

std::string read_text_file(const std::string& path, std::string_view kind) {
  const InputFile file = open_input_file(path, kind);
  // One byte past the cap tells a file that is too long from one that just fits.
  std::string text;
  if (!read_up_to(file.get(), kMaxTextFileBytes + 1, text))
    throw input_error(path, 0, "read error");
  if (text.size() > kMaxTextFileBytes)
    throw input_error(path, 0,
                      "more than " + std::to_string(kMaxTextFileBytes >> 20) + " MiB: not a " +
                          std::string(kind) + " file");
  return text;
}

InputError yaml_error(const std::string& source_name, const YAML::Exception& e) {
  const int line = e.mark.line >= 0 ? e.mark.line + 1 : 0;
  // yaml-cpp stops nesting it cannot parse without exhausting the stack, calling it "bad file".
  if (const auto* deep = dynamic_cast<const YAML::DeepRecursion*>(&e))
    return input_error(source_name, line,
                       "YAML error: lists or maps nested " + std::to_string(deep->depth()) +
                           " deep here, deeper than the parser follows");
  const std::string message = e.msg.empty() ? std::string(e.what()) : e.msg;
  return input_error(source_name, line, "YAML error: " + message);
}

}  // namespace sar
