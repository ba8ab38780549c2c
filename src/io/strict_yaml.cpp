#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <groundhog/core/input_error.h>
#include <groundhog/io/strict_yaml.h>
#include <groundhog/io/text_format.h>

namespace groundhog::io {
namespace {

std::string at_mark(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return source + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
}

// A pass over the parser's events before the tree is built: the tree holds neither how many documents
// the text had nor, cheaply, how deep it goes.
class ShapeCheck : public YAML::EventHandler {
 public:
  explicit ShapeCheck(const std::string& source) : source_(source) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw InputError(at_mark(source_, mark) +
                       ": a second YAML document (after '---' or '...'): a file holds one document");
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    enter(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    enter(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void enter(const YAML::Mark& mark) {
    if (++depth_ > kMaxYamlDepth) {
      throw InputError(at_mark(source_, mark) + ": nested deeper than " + std::to_string(kMaxYamlDepth) +
                       " mappings and lists, the most a file may have");
    }
  }

  const std::string& source_;
  int documents_ = 0;
  int depth_ = 0;
};

// Where a flow mapping or list the parser could not find the end of was opened, or the quote that swallowed
// its end: the parser reports where it gave up, often many lines further on. Read roughly (block scalars
// are not followed), so given as a hint; empty when nothing is left open before `offset`.
std::string what_was_left_open(const std::string& text, std::size_t offset) {
  struct Open {
    char what;
    int line, column;
  };
  std::vector<Open> brackets;
  std::optional<Open> quote;
  int line = 1;
  int column = 1;
  bool comment = false;
  for (std::size_t i = 0; i < std::min(offset, text.size()); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      column = 1;
      comment = false;
      continue;
    }
    if (comment) {
    } else if (quote) {
      if (c == quote->what && !(c == '"' && i > 0 && text[i - 1] == '\\')) quote.reset();
    } else if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      comment = true;
    } else if (c == '"' || c == '\'') {
      // A quote opens a scalar only where one starts, not inside a word (it's, 5'10").
      if (i == 0 || std::string_view(" \t\n[{,:").find(text[i - 1]) != std::string_view::npos)
        quote = Open{c, line, column};
    } else if (c == '{' || c == '[') {
      brackets.push_back({c, line, column});
    } else if ((c == '}' || c == ']') && !brackets.empty()) {
      brackets.pop_back();
    }
    ++column;
  }
  const auto where = [](const Open& o) { return std::to_string(o.line) + ":" + std::to_string(o.column); };
  if (quote)
    return std::string(" (the quote ") + quote->what + " opened at " + where(*quote) + " is not closed)";
  if (!brackets.empty())
    return std::string(" (the '") + brackets.back().what + "' opened at " + where(brackets.back()) +
           " is not closed)";
  return {};
}

// from_chars takes no leading '+', YAML does.
std::string_view without_plus(std::string_view text) {
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  return text;
}

}  // namespace

StrictNode StrictNode::parse(const std::string& text, const std::string& source) {
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    ShapeCheck shape(source);
    while (parser.HandleNextDocument(shape)) {
    }
    return StrictNode(YAML::Load(text), "", std::make_shared<const std::string>(source));
  } catch (const YAML::ParserException& e) {
    const bool unclosed = e.msg.find("flow not found") != std::string::npos;
    throw InputError(at_mark(source, e.mark) + ": YAML syntax error: " + e.msg +
                     (unclosed && !e.mark.is_null()
                          ? what_was_left_open(text, static_cast<std::size_t>(e.mark.pos))
                          : std::string()));
  }
}

StrictNode::StrictNode(YAML::Node node, std::string path, std::shared_ptr<const std::string> source)
    : node_(std::move(node)), path_(std::move(path)), source_(std::move(source)) {}

void StrictNode::given_by(const YAML::Node& node, const std::string& label) {
  if (!given_) given_ = std::make_shared<std::vector<Given>>();
  given_->push_back({node, std::make_shared<const std::string>(label)});
}

StrictNode StrictNode::child(YAML::Node node, std::string path, const YAML::Node& owner) const {
  StrictNode out(std::move(node), std::move(path), source_);
  out.given_ = given_;
  out.at_line_ = at_line_;
  if (!given_) return out;
  // The last override to give a node wins: it is the one that put it there.
  for (const Given& given : *given_) {
    if (given.node.is(owner)) {
      out.source_ = given.label;
      out.at_line_ = false;
    }
  }
  return out;
}

std::string StrictNode::position() const { return at_line_ ? at_mark(*source_, node_.Mark()) : *source_; }

int StrictNode::line() const { return at_line_ && !node_.Mark().is_null() ? node_.Mark().line + 1 : 0; }

std::string StrictNode::where() const {
  std::string at = position();
  if (!path_.empty()) at += ": " + path_;
  return at;
}

void StrictNode::fail(const std::string& message) const { fail_as(message, false); }

void StrictNode::fail_as(const std::string& message, bool unknown_key) const {
  if (at_line_) throw InputError(where() + ": " + message);
  throw InputError(where() + ": " + message, {*source_, path_, unknown_key});
}

void StrictNode::fail_key(const std::string& key, const std::string& message) const {
  for (const auto& item : node_) {
    if (item.first.IsScalar() && item.first.Scalar() == key)
      child(item.first, child_path(key), item.second).fail(message);
  }
  child(node_, child_path(key), node_).fail(message);  // not a key of this mapping: told at the mapping
}

// yaml-cpp tags a quoted scalar "!", a plain one "?".
bool StrictNode::quoted() const { return node_.Tag() == "!"; }

std::string StrictNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

std::string StrictNode::describe_type() const {
  if (node_.IsMap()) return "a mapping";
  if (node_.IsSequence()) return "a list";
  if (node_.IsNull()) return "empty";
  return "'" + node_.Scalar() + "'";
}

// Done where a mapping is read rather than by a walk of the whole document at parse time: aliases can make
// a small document a huge tree, and the reader only ever looks at what it needs.
void StrictNode::check_keys() const {
  if (keys_->checked) return;
  std::map<std::string, int> first_line;
  for (const auto& item : node_) {
    const StrictNode key = child(item.first, path_, item.second);
    if (!key.is_scalar()) key.fail("a key must be a plain name, not " + key.describe_type());
    const std::string& name = item.first.Scalar();
    const auto [first, inserted] = first_line.emplace(name, item.first.Mark().line + 1);
    if (!inserted) {
      child(item.first, child_path(name), item.second)
          .fail("given twice (first on line " + std::to_string(first->second) + ")");
    }
  }
  keys_->checked = true;
}

bool StrictNode::has(const std::string& key) const {
  if (!node_.IsMap()) fail("must be a mapping of keys, not " + describe_type());
  check_keys();
  keys_->known.insert(key);
  return static_cast<bool>(node_[key]);
}

namespace {

// Edits (insertions, deletions, substitutions) from a to b: how a typed key may be a misspelt one.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

StrictNode StrictNode::operator[](const std::string& key) const {
  if (!has(key)) {
    // A key given in its place, misspelt, is told at its line.
    for (const auto& item : node_) {
      const std::string& given = item.first.Scalar();
      if (keys_->known.count(given) == 0 && edit_distance(given, key) <= 2)
        child(item.first, child_path(given), item.second)
            .fail_as("unknown key: is it '" + key + "', which is required here, misspelt?", true);
    }
    fail("missing required key '" + key + "'");
  }
  keys_->used.insert(key);
  const YAML::Node value = node_[key];
  return child(value, child_path(key), value);
}

std::optional<StrictNode> StrictNode::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  keys_->used.insert(key);
  const YAML::Node value = node_[key];
  return child(value, child_path(key), value);
}

void StrictNode::finish() const {
  if (!node_.IsMap()) return;
  check_keys();
  for (const auto& item : node_) {
    const std::string key = item.first.Scalar();
    if (keys_->used.count(key) != 0) continue;
    std::string known;
    for (const std::string& k : keys_->known) known += (known.empty() ? "" : ", ") + k;
    const std::string hint = known.empty() ? "" : " (known keys: " + known + ")";
    child(item.first, child_path(key), item.second).fail_as("unknown key" + hint, true);
  }
}

std::vector<StrictNode> StrictNode::items() const {
  if (!node_.IsSequence()) fail("must be a list, not " + describe_type());
  std::vector<StrictNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    out.push_back(child(item, path_ + "[" + std::to_string(i) + "]", item));
  }
  return out;
}

std::vector<StrictNode> StrictNode::items(std::size_t min, std::size_t max) const {
  std::vector<StrictNode> out = items();
  if (out.size() < min || out.size() > max) {
    const std::string count =
        min == max ? std::to_string(min) : std::to_string(min) + " to " + std::to_string(max);
    fail("must have " + count + " items, not " + std::to_string(out.size()));
  }
  return out;
}

double StrictNode::as_double() const {
  if (!node_.IsScalar()) fail("must be a number, not " + describe_type());
  const std::string& text = node_.Scalar();
  if (quoted()) fail("must be a number, not the text \"" + text + "\" (write numbers without quotes)");
  const std::string_view digits = without_plus(text);
  const std::optional<double> value = parse_number<double>(digits);
  // YAML spells them .nan and .inf; from_chars reads nan and inf.
  const bool non_finite = text.find("nan") != std::string::npos || text.find("NaN") != std::string::npos ||
                          text.find("inf") != std::string::npos || text.find("Inf") != std::string::npos;
  if (non_finite || (value && !std::isfinite(*value))) fail("must be a finite number, not " + text);
  if (!value && out_of_range<double>(digits)) {
    const bool huge = std::isinf(std::strtod(std::string(digits).c_str(), nullptr));
    fail("out of range: " + text +
         (huge ? " is beyond the largest number there is, about 1.8e308" : " is too near 0 to tell from 0"));
  }
  if (!value) fail("must be a number, not '" + text + "'");
  return *value;
}

double StrictNode::as_double(double lo, double hi, bool lo_open) const {
  const double value = as_double();
  if (value < lo || value > hi || (lo_open && value == lo)) {
    fail("must be in " + std::string(lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
         "], not " + node_.Scalar());
  }
  return value;
}

double StrictNode::as_positive() const {
  const double value = as_double();
  if (!(value > 0.0)) fail("must be > 0, not " + node_.Scalar());
  return value;
}

std::int64_t StrictNode::as_int(std::int64_t lo, std::int64_t hi) const {
  if (!node_.IsScalar()) fail("must be a whole number, not " + describe_type());
  const std::string& text = node_.Scalar();
  if (quoted()) fail("must be a whole number, not the text \"" + text + "\" (write numbers without quotes)");
  const std::string_view digits = without_plus(text);
  const std::optional<std::int64_t> value = parse_number<std::int64_t>(digits);
  const auto range = [&] {
    fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not " + node_.Scalar());
  };
  if (!value && out_of_range<std::int64_t>(digits)) range();
  if (!value) fail("must be a whole number, not '" + node_.Scalar() + "'");
  if (*value < lo || *value > hi) {
    fail("must be in " + std::to_string(lo) + ".." + std::to_string(hi) + ", not " + node_.Scalar());
  }
  return *value;
}

std::int64_t StrictNode::as_int_clamped(std::int64_t lo, std::int64_t hi) const {
  if (node_.IsScalar() && !quoted()) {
    const std::string_view digits = without_plus(node_.Scalar());
    if (out_of_range<std::int64_t>(digits)) return digits.starts_with('-') ? lo : hi;
  }
  return std::clamp(
      as_int(std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()), lo, hi);
}

bool StrictNode::as_bool() const {
  if (node_.IsScalar()) {
    const std::string& text = node_.Scalar();
    if (text == "true") return true;
    if (text == "false") return false;
  }
  fail("must be true or false, not " + describe_type());
}

bool StrictNode::as_flag() const {
  if (node_.IsScalar()) {
    const std::string& text = node_.Scalar();
    if (text == "true" || text == "1") return true;
    if (text == "false" || text == "0") return false;
  }
  fail("must be 0, 1, true or false, not " + describe_type());
}

std::size_t StrictNode::choice_index(const std::vector<std::string_view>& names) const {
  if (node_.IsScalar()) {
    const auto match = std::find(names.begin(), names.end(), node_.Scalar());
    if (match != names.end()) return static_cast<std::size_t>(match - names.begin());
  }
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i) {
    list += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + std::string(names[i]);
  }
  fail("must be " + list + ", not " + describe_type());
}

std::string StrictNode::as_string() const {
  if (!node_.IsScalar()) fail("must be a text, not " + describe_type());
  return node_.Scalar();
}

Eigen::Vector2d StrictNode::as_vec2() const {
  if (!node_.IsSequence() || node_.size() != 2) fail("must be a point [x, y], not " + describe_type());
  const std::vector<StrictNode> xy = items();
  return {xy[0].as_double(), xy[1].as_double()};
}

Eigen::Vector2d StrictNode::as_vec2(double lo, double hi) const {
  if (!node_.IsSequence() || node_.size() != 2) fail("must be a point [x, y], not " + describe_type());
  const std::vector<StrictNode> xy = items();
  return {xy[0].as_double(lo, hi), xy[1].as_double(lo, hi)};
}

double StrictNode::as_time_of_day() const {
  const std::string text = as_string();
  const auto bad = [&] { fail("must be a time of day HH:MM or HH:MM:SS, not '" + text + "'"); };
  std::vector<int> fields;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t colon = std::min(text.find(':', start), text.size());
    const std::optional<int> value =
        colon - start == 2 ? parse_number<int>(text.substr(start, 2)) : std::nullopt;
    if (!value || *value < 0) bad();
    fields.push_back(*value);
    start = colon + 1;
  }
  if (fields.size() < 2 || fields.size() > 3 || fields[1] > 59 || (fields.size() == 3 && fields[2] > 59))
    bad();
  const double seconds = fields[0] * 3600.0 + fields[1] * 60.0 + (fields.size() == 3 ? fields[2] : 0);
  if (seconds > 24 * 3600.0) fail("must be a time of day between 00:00 and 24:00, not '" + text + "'");
  return seconds;
}

double StrictNode::as_time_in_day() const {
  const double seconds = as_time_of_day();
  if (seconds >= 24 * 3600.0) {
    fail("must be a time of day from 00:00 to 23:59:59, not '" + node_.Scalar() +
         "' (24:00 would be the next weekday's 00:00)");
  }
  return seconds;
}

double StrictNode::get(const std::string& key, double fallback) const {
  const auto child = optional(key);
  return child ? child->as_double() : fallback;
}

double StrictNode::get_positive(const std::string& key, double fallback) const {
  const auto child = optional(key);
  return child ? child->as_positive() : fallback;
}

double StrictNode::get_positive(const std::string& key, double fallback, double hi) const {
  const auto child = optional(key);
  return child ? child->as_double(0.0, hi, true) : fallback;
}

double StrictNode::get_in(const std::string& key, double fallback, double lo, double hi) const {
  const auto child = optional(key);
  return child ? child->as_double(lo, hi) : fallback;
}

bool StrictNode::get(const std::string& key, bool fallback) const {
  const auto child = optional(key);
  return child ? child->as_bool() : fallback;
}

std::string StrictNode::get(const std::string& key, const std::string& fallback) const {
  const auto child = optional(key);
  return child ? child->as_string() : fallback;
}

}  // namespace groundhog::io
