#include "scene/case_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

namespace periship::scene {

// Shared by all sections of one file. Read keys are kept per section path rather than per
// Section object, so child("solver") called twice still counts as one section.
struct Section::Document {
  std::string file;
  YAML::Node root;
  std::map<std::string, std::set<std::string>> read;  // section path -> keys read or asked for
  std::map<std::string, std::string> overrides;       // key path -> "--set" assignment text
};

struct Section::Entry {
  YAML::Node key;
  YAML::Node value;
  int line = 0;  // of the value, or of the key when the value has no position (null)
};

namespace {

// yaml-cpp lines are 0-based. A node without position (default-constructed) has a null mark.
int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? 0 : mark.line + 1;
}

// Case-insensitive edit distance: "Safety_Factor" is as much a typo as "safty_factor".
std::size_t levenshtein(const std::string& a_in, const std::string& b_in) {
  const std::string a = lower(a_in), b = lower(b_in);
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// Nearest candidate, if close enough to be a plausible typo rather than a random other word.
template <typename Strings>
std::optional<std::string> nearest(const std::string& word, const Strings& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& c : candidates) {
    const std::size_t d = levenshtein(word, c);
    const std::size_t limit = std::max<std::size_t>(1, std::min(word.size(), c.size()) / 2);
    if (d <= limit && (!best || d < best_distance)) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

template <typename Strings>
std::string join(const Strings& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// Documents of a YAML stream, counted from the parser's events without building nodes.
// Not YAML::LoadAll: in yaml-cpp 0.7 it loops for ever, allocating a null document each turn,
// on a token that cannot start a value at the top level, e.g. a stray ',' (yaml-cpp issue
// 1040, fixed upstream by pull request 1319). Here a document that starts where the previous
// one started made no progress: the parser is stuck there.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  YAML::Mark second;                   // start of the second document
  std::optional<YAML::Mark> stuck_at;  // where the parser stopped making progress
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents > 0 && mark.pos == last_.pos) stuck_at = mark;
    if (++documents == 2) second = mark;
    last_ = mark;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  YAML::Mark last_;
};

DocumentCounter count_documents(const std::string& yaml) {
  std::istringstream in(yaml);
  YAML::Parser parser(in);
  DocumentCounter counter;
  while (!counter.stuck_at && parser.HandleNextDocument(counter)) {}
  return counter;
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Sequence: return "a sequence";
    case YAML::NodeType::Scalar: return "\"" + node.Scalar() + "\"";
    default: return "nothing";
  }
}

// "a sequence of 3 lengths, such as [0, 0, 1]" (size 3), "a sequence of numbers, such as [1, 2]".
std::string expected_sequence(Dimension dim, std::size_t size) {
  const std::string plural = dim == Dimension::Dimensionless ? "numbers" : std::string(dimension_name(dim)) + "s";
  return size == 3 ? "a sequence of 3 " + plural + ", such as [0, 0, 1]" : "a sequence of " + plural + ", such as [1, 2]";
}

// Bounds are printed in SI with the unit, except 0, which needs none.
std::string bound(double v, Dimension dim) { return v == 0 ? "0" : format_quantity(v, dim); }

}  // namespace

std::string range_text(const Range& r, Dimension dim) {
  const bool has_min = r.min != -std::numeric_limits<double>::infinity();
  const bool has_max = r.max != std::numeric_limits<double>::infinity();
  if (!has_min && !has_max) return "";
  if (has_min && has_max)
    return std::string("in ") + (r.min_inclusive ? "[" : "(") + bound(r.min, dim) + ", " + bound(r.max, dim) +
           (r.max_inclusive ? "]" : ")");
  if (has_min) return (r.min_inclusive ? ">= " : "> ") + bound(r.min, dim);
  return (r.max_inclusive ? "<= " : "< ") + bound(r.max, dim);
}

std::string range_text(std::int64_t min, std::int64_t max) {
  if (min == std::numeric_limits<std::int64_t>::min()) return "<= " + std::to_string(max);
  if (max == std::numeric_limits<std::int64_t>::max()) return ">= " + std::to_string(min);
  return "in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
}

namespace {

std::optional<std::int64_t> parse_int(std::string_view s) {
  s = trim(s);
  std::size_t start = 0;
  if (!s.empty() && s[0] == '+') {
    if (s.size() > 1 && s[1] == '-') return std::nullopt;  // "+-3"
    start = 1;
  }
  std::int64_t v = 0;
  const char* first = s.data() + start;
  const char* last = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (ec != std::errc() || ptr != last || first == last) return std::nullopt;
  return v;
}

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// One step of an override path: "bodies[0]" is name "bodies" with index 0.
struct Step {
  std::string name;
  std::vector<std::size_t> indices;
};

// Override errors are about the command line, not the file: file "--set", no line.
[[noreturn]] void fail_override(const std::string& key, const std::string& message) {
  throw InputError("--set", 0, key, message);
}

std::vector<Step> parse_override_path(const std::string& path) {
  const std::string malformed = "malformed key path: ";
  std::vector<Step> steps;
  std::size_t i = 0;
  while (true) {
    Step step;
    while (i < path.size() && path[i] != '.' && path[i] != '[') {
      if (path[i] == ']') fail_override(path, malformed + "unmatched ']'");
      step.name += path[i++];
    }
    step.name = trim(step.name);
    if (step.name.empty()) fail_override(path, malformed + "empty key name in the path");
    while (i < path.size() && path[i] == '[') {
      const auto close = path.find(']', i);
      const std::string digits(close == std::string::npos ? "" : trim(path.substr(i + 1, close - i - 1)));
      const auto index = all_digits(digits) ? parse_int(digits) : std::nullopt;
      if (!index) fail_override(path, malformed + "an index must be a whole number in brackets, such as [0]");
      step.indices.push_back(static_cast<std::size_t>(*index));
      i = close + 1;
    }
    steps.push_back(std::move(step));
    if (i == path.size()) return steps;
    if (path[i] != '.') fail_override(path, malformed + "expected '.' or '[' after ']'");
    ++i;
  }
}

std::string canonical(const std::vector<Step>& steps) {
  std::string out;
  for (const Step& s : steps) {
    out += (out.empty() ? "" : ".") + s.name;
    for (std::size_t i : s.indices) out += "[" + std::to_string(i) + "]";
  }
  return out;
}

}  // namespace

// ---- construction ------------------------------------------------------------------------

Section::Section(std::shared_ptr<Document> doc, YAML::Node node, std::string path, int line)
    : doc_(std::move(doc)), node_(std::move(node)), path_(std::move(path)), line_(line) {}

Section Section::load_string(const std::string& yaml, const std::string& pseudo_file_name) {
  YAML::Node root;
  try {
    // yaml-cpp's Load() would silently drop every document after the first: count them.
    const DocumentCounter count = count_documents(yaml);
    if (count.stuck_at)
      throw InputError(pseudo_file_name, count.stuck_at->line + 1, "",
                       "YAML syntax error: " +
                           (static_cast<std::size_t>(count.stuck_at->pos) < yaml.size()
                                ? "'" + std::string(1, yaml[static_cast<std::size_t>(count.stuck_at->pos)]) + "'"
                                : std::string("the end of the file")) +
                           " cannot start a value here");
    if (count.documents > 1)
      throw InputError(
          pseudo_file_name, count.second.line + 1, "",
          "holds " + std::to_string(count.documents) + " YAML documents (separated by '---'); a case file holds one");
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw InputError(pseudo_file_name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (root.IsNull()) throw InputError(pseudo_file_name, 0, "", "the case file is empty");
  if (!root.IsMap())
    throw InputError(pseudo_file_name, line_of(root), "",
                     "the top level must be a mapping of 'key: value' lines, got " + describe(root));

  return Section(std::make_shared<Document>(Document{pseudo_file_name, root, {}, {}}), root, "", 0);
}

Section Section::load_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(name, 0, "", "cannot read case file: it is a directory");
  // A device or a pipe (/dev/zero) would be read for ever; a case file is a few kB of text.
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(name, 0, "", "cannot read case file: it is not a regular file");
  if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > kMaxCaseFileBytes)
    throw InputError(name, 0, "", "the case file is larger than 16 MiB; a case is a few kB of YAML");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(name, 0, "", std::string("cannot open case file: ") + (err != 0 ? std::strerror(err) : "unknown error"));
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(name, 0, "", "cannot read case file: I/O error");
  return load_string(text.str(), name);
}

const std::string& Section::file() const { return doc_->file; }

// ---- lookup and errors -------------------------------------------------------------------

std::string Section::key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

bool Section::find(const std::string& key, Entry& out) const {
  if (!node_.IsMap()) return false;
  // Iterate rather than node_[key]: we need the key's own mark, and the first of duplicate
  // keys, consistently with how apply_override() picks them.
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) {
      out.key = it->first;
      out.value = it->second;
      out.line = it->second.IsNull() ? 0 : line_of(it->second);
      if (out.line == 0) out.line = line_of(it->first);
      return true;
    }
  }
  return false;
}

bool Section::lookup(const std::string& key, Entry& out) const {
  doc_->read[path_].insert(key);
  return find(key, out);
}

InputError Section::error_at(const std::string& full_key, int line, const std::string& message) const {
  // A value that came from --set (or sits in a mapping --set created) has no file line;
  // name the assignment instead. The longest matching override path is the most specific.
  const std::string* origin = nullptr;
  std::size_t origin_length = 0;
  for (const auto& [path, assignment] : doc_->overrides) {
    const bool covers = full_key.compare(0, path.size(), path) == 0 &&
                        (full_key.size() == path.size() || full_key[path.size()] == '.' || full_key[path.size()] == '[');
    if (covers && (origin == nullptr || path.size() > origin_length)) {
      origin = &assignment;
      origin_length = path.size();
    }
  }
  if (origin != nullptr) return InputError("--set " + *origin, 0, full_key, message);
  return InputError(doc_->file, line, full_key, message);
}

InputError Section::error(const std::string& key, const std::string& message) const {
  Entry e;
  return error_at(key_path(key), find(key, e) ? e.line : line_, message);
}

bool Section::has(const std::string& key) const {
  Entry e;
  return lookup(key, e);
}

// ---- quantities --------------------------------------------------------------------------

double Section::to_quantity(const YAML::Node& value, const std::string& full_key, int line, Dimension dim,
                            const Range& range) const {
  if (value.IsNull()) throw error_at(full_key, line, "has no value; expected " + expected_quantity(dim));
  if (!value.IsScalar()) throw error_at(full_key, line, "expected " + expected_quantity(dim) + ", got " + describe(value));
  const std::string& text = value.Scalar();
  double v = 0;
  try {
    v = parse_quantity(text, dim);
  } catch (const UnitError& e) {
    throw error_at(full_key, line, e.what());
  }
  // Every length of a case (positions and sizes alike) within 1000 km of the origin: far beyond
  // any ice field, and near enough that a lattice spacing of 1 um stays far above the round-off
  // of a coordinate (1e6 m x 2.2e-16 = 2e-10 m), so no two points can fall on one position.
  if (dim == Dimension::Length && !(std::abs(v) <= kMaxCaseLength))
    throw error_at(full_key, line,
                   "a length beyond 1000 km (got " + format_quantity(v, dim) + "); accepted: lengths within +-1000 km (+-1e6 m)");
  if (!range.contains(v)) {
    // Show the SI value the bounds are in; also the user's text when it used another unit.
    const std::string si = format_quantity(v, dim);
    const std::string written(trim(text));
    const bool same = written == si || parse_number(written).has_value();
    throw error_at(full_key, line, "must be " + range_text(range, dim) + " (got " + (same ? si : written + " = " + si) + ")");
  }
  return v;
}

double Section::quantity(const std::string& key, Dimension dim, std::optional<double> default_value, Range range) {
  Entry e;
  if (lookup(key, e)) return to_quantity(e.value, key_path(key), e.line, dim, range);
  if (!default_value) throw error_at(key_path(key), line_, "required key is missing; expected " + expected_quantity(dim));
  return *default_value;
}

std::vector<double> Section::to_list(const Entry& entry, const std::string& full_key, Dimension dim,
                                     std::size_t expected_size) const {
  const std::string what = expected_sequence(dim, expected_size);
  if (!entry.value.IsSequence())
    throw error_at(full_key, entry.line,
                   (entry.value.IsNull() ? "has no value; expected " : "expected ") + what +
                       (entry.value.IsNull() ? "" : ", got " + describe(entry.value)));
  if (expected_size != 0 && entry.value.size() != expected_size)
    throw error_at(full_key, entry.line,
                   "expected " + std::to_string(expected_size) + " values, got " + std::to_string(entry.value.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < entry.value.size(); ++i) {
    const YAML::Node item = entry.value[i];
    const int line = line_of(item) != 0 ? line_of(item) : entry.line;
    out.push_back(to_quantity(item, full_key + "[" + std::to_string(i) + "]", line, dim, {}));
  }
  return out;
}

std::array<double, 3> Section::vector3(const std::string& key, Dimension dim,
                                       std::optional<std::array<double, 3>> default_value) {
  Entry e;
  if (!lookup(key, e)) {
    if (!default_value) throw error_at(key_path(key), line_, "required key is missing; expected " + expected_sequence(dim, 3));
    return *default_value;
  }
  const auto v = to_list(e, key_path(key), dim, 3);
  return {v[0], v[1], v[2]};
}

std::vector<double> Section::quantity_list(const std::string& key, Dimension dim) {
  Entry e;
  if (!lookup(key, e)) return {};
  return to_list(e, key_path(key), dim, 0);
}

// ---- other scalars -----------------------------------------------------------------------

std::int64_t Section::integer(const std::string& key, std::int64_t default_value, std::int64_t min, std::int64_t max) {
  Entry e;
  if (!lookup(key, e)) return default_value;
  const std::string path = key_path(key);
  if (!e.value.IsScalar()) throw error_at(path, e.line, "expected a whole number, got " + describe(e.value));
  const auto v = parse_int(e.value.Scalar());
  if (!v) throw error_at(path, e.line, "\"" + e.value.Scalar() + "\" is not a whole number");
  if (*v < min || *v > max) throw error_at(path, e.line, "must be " + range_text(min, max) + " (got " + std::to_string(*v) + ")");
  return *v;
}

bool Section::flag(const std::string& key, bool default_value) {
  Entry e;
  if (!lookup(key, e)) return default_value;
  if (e.value.IsScalar() && e.value.Scalar() == "true") return true;
  if (e.value.IsScalar() && e.value.Scalar() == "false") return false;
  throw error_at(key_path(key), e.line, "expected true or false, got " + describe(e.value));
}

std::string Section::choice(const std::string& key, const std::string& default_value, const std::vector<std::string>& allowed) {
  Entry e;
  if (!lookup(key, e)) return default_value;
  const std::string path = key_path(key);
  if (!e.value.IsScalar()) throw error_at(path, e.line, "expected one of " + join(allowed) + ", got " + describe(e.value));
  const std::string& v = e.value.Scalar();
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
  std::string msg = "unknown value \"" + v + "\"; accepted values: " + join(allowed);
  if (const auto near = nearest(v, allowed)) msg += " (did you mean \"" + *near + "\"?)";
  throw error_at(path, e.line, msg);
}

std::string Section::text(const std::string& key, const std::string& default_value) {
  Entry e;
  if (!lookup(key, e)) return default_value;
  if (e.value.IsNull()) throw error_at(key_path(key), e.line, "has no value; expected text");
  if (!e.value.IsScalar()) throw error_at(key_path(key), e.line, "expected text, got " + describe(e.value));
  return e.value.Scalar();
}

// ---- nesting -----------------------------------------------------------------------------

Section Section::child(const std::string& key) {
  Entry e;
  if (!has_child(key) || !find(key, e)) return Section(doc_, YAML::Node(), key_path(key), line_);
  // The section starts at its key ("solver:"), which is where a missing key belongs.
  return Section(doc_, e.value, key_path(key), line_of(e.key));
}

bool Section::has_child(const std::string& key) const {
  Entry e;
  if (!lookup(key, e)) return false;
  if (!e.value.IsMap() && !e.value.IsNull())
    throw error_at(key_path(key), e.line, "expected a mapping of indented 'key: value' lines, got " + describe(e.value));
  return true;
}

std::vector<Section> Section::children(const std::string& key) {
  Entry e;
  const std::string path = key_path(key);
  if (!lookup(key, e) || e.value.IsNull()) return {};
  if (!e.value.IsSequence())
    throw error_at(path, e.line, "expected a sequence of mappings (entries starting with '- '), got " + describe(e.value));
  std::vector<Section> out;
  for (std::size_t i = 0; i < e.value.size(); ++i) {
    const YAML::Node item = e.value[i];
    const std::string item_path = path + "[" + std::to_string(i) + "]";
    const int line = line_of(item) != 0 ? line_of(item) : e.line;
    if (!item.IsMap()) throw error_at(item_path, line, "expected a mapping of 'key: value' lines, got " + describe(item));
    out.push_back(Section(doc_, item, item_path, line));
  }
  return out;
}

void Section::finish() const {
  if (!node_.IsMap()) return;
  const std::set<std::string>& known = doc_->read[path_];
  std::map<std::string, int> seen;  // key -> line, to report duplicates
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const YAML::Node k = it->first;  // a copy: it->first lives in a temporary proxy
    if (!k.IsScalar()) throw error_at(path_, line_of(k), "a key must be a plain name, got " + describe(k));
    const std::string& name = k.Scalar();
    const std::string path = key_path(name);
    if (const auto first = seen.find(name); first != seen.end())
      throw error_at(path, line_of(k), "duplicate key (first given on line " + std::to_string(first->second) + ")");
    seen.emplace(name, line_of(k));
    if (known.count(name) != 0) continue;

    std::string msg = "unknown key '" + name + "'";
    if (const auto near = nearest(name, known))
      msg += " (did you mean '" + *near + "'?)";
    else if (!known.empty())
      msg += " (accepted here: " + join(known) + ")";
    throw error_at(path, line_of(k), msg);
  }
}

// ---- command-line overrides --------------------------------------------------------------

void Section::apply_override(const std::string& assignment_in) {
  if (!path_.empty()) throw std::logic_error("Section::apply_override: only the root section takes overrides");
  const std::string assignment(trim(assignment_in));

  const auto eq = assignment.find('=');
  if (eq == std::string::npos) fail_override("", "expected KEY.PATH=VALUE, got \"" + assignment + "\"");
  const std::string path_text(trim(assignment.substr(0, eq)));
  const std::string value_text(trim(assignment.substr(eq + 1)));
  if (path_text.empty()) fail_override("", "expected KEY.PATH=VALUE, got \"" + assignment + "\" (the key path is empty)");
  const std::vector<Step> steps = parse_override_path(path_text);
  const std::string key = canonical(steps);
  if (value_text.empty()) fail_override(key, "no value after '='");

  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    fail_override(key, "value \"" + value_text + "\" is not valid YAML: " + e.msg);
  }
  // "~" or "null" removes the key (to switch a ship's mode, say: --set ship.thrust=~); any
  // other value that YAML reads as null is a slip.
  const bool remove = value_text == "~" || value_text == "null";
  if (value.IsNull() && !remove) fail_override(key, "no value after '='");
  if (value.IsMap()) fail_override(key, "value \"" + value_text + "\" is a mapping; set its keys one at a time");

  const auto refuse_mapping = [&](const YAML::Node& existing, const std::string& at) {
    if (existing.IsMap()) fail_override(at, "'" + at + "' is a mapping; set its keys one at a time (" + at + ".KEY=VALUE)");
  };

  // Walk down, creating missing mappings. cur.reset() rebinds the handle: plain assignment
  // of a yaml-cpp Node would overwrite the node it refers to.
  YAML::Node cur = doc_->root;
  std::string walked;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const Step& step = steps[s];
    const bool last_step = s + 1 == steps.size();
    if (!cur.IsMap())
      fail_override(
          key, "'" + walked + "' is " +
                   (cur.IsSequence() ? "a sequence; pick an entry with " + walked + "[N]" : describe(cur) + ", not a mapping") +
                   ", so it has no key '" + step.name + "'");
    walked += (walked.empty() ? "" : ".") + step.name;

    const YAML::Node& const_cur = cur;
    const YAML::Node existing = const_cur[step.name];
    if (remove) {
      if (!step.indices.empty()) fail_override(key, "an entry of a sequence cannot be removed; remove the whole key");
      if (!existing.IsDefined()) return;  // nothing to remove (and no section is created for it)
      if (last_step) {
        cur.remove(step.name);
        doc_->overrides[key] = assignment;
        return;
      }
    }
    if (last_step && step.indices.empty()) {
      if (existing.IsDefined()) refuse_mapping(existing, walked);
      cur[step.name] = value;
      doc_->overrides[key] = assignment;
      return;
    }
    if (!existing.IsDefined() || existing.IsNull()) {
      if (!step.indices.empty())
        fail_override(key, "'" + walked + "' does not exist, so it has no entry [" + std::to_string(step.indices.front()) + "]");
      if (!existing.IsDefined()) doc_->overrides.emplace(walked, assignment);  // created here
      cur[step.name] = YAML::Node(YAML::NodeType::Map);
    }
    YAML::Node next = cur[step.name];
    cur.reset(next);

    for (std::size_t k = 0; k < step.indices.size(); ++k) {
      const std::size_t index = step.indices[k];
      if (!cur.IsSequence())
        fail_override(
            key, "'" + walked + "' is " + describe(cur) + ", not a sequence, so it has no entry [" + std::to_string(index) + "]");
      if (index >= cur.size())
        fail_override(key, "'" + walked + "' has " + std::to_string(cur.size()) + " entries, so it has no entry [" +
                               std::to_string(index) + "]");
      walked += "[" + std::to_string(index) + "]";
      if (last_step && k + 1 == step.indices.size()) {
        refuse_mapping(cur[index], walked);
        cur[index] = value;
        doc_->overrides[key] = assignment;
        return;
      }
      YAML::Node item = cur[index];
      cur.reset(item);
    }
  }
}

}  // namespace periship::scene
