// The key reference (docs/case-keys.md): the key description walked once, every branch taken,
// one table per section.
#include "scene/case_keys.hpp"

namespace periship::scene {
namespace {

std::string code(const std::string& s) { return "`" + s + "`"; }

std::string unit_of(Dimension dim, const char* suffix = "") {
  const std::string name = dim == Dimension::Dimensionless ? (*suffix ? "number" : "—") : std::string(dimension_name(dim));
  return name + suffix;
}

std::string number_text(double v, Dimension dim) { return v == 0 ? "0" : format_quantity(v, dim); }

class Reference : public KeyVisitor {
 public:
  struct Table {
    std::string path, help;
    std::vector<std::string> rows;
  };
  std::vector<Table> tables;
  std::vector<std::string> paths;  // dotted, every key in visiting order

  Reference() { tables.push_back({"", "The top level of a case file.", {}}); }

  bool given(const Key&, bool) override { return true; }
  void when(bool, const char* condition, const std::function<void()>& keys) override {
    conditions_.push_back(condition);
    keys();
    conditions_.pop_back();
  }
  void quantity(const Key& k, double&, Dimension dim, std::optional<double> def, Range range) override {
    row(k, unit_of(dim), def ? number_text(*def, dim) : "required", range_text(range, dim));
  }
  void integer(const Key& k, std::int64_t&, std::int64_t def, std::int64_t min, std::int64_t max) override {
    row(k, "whole", std::to_string(def), range_text(min, max));
  }
  void flag(const Key& k, bool&, bool def) override { row(k, "flag", code(def ? "true" : "false"), ""); }
  void text(const Key& k, std::string&, const std::string& def) override {
    row(k, "text", def.empty() ? "empty" : code(def), "");
  }
  void choice(const Key& k, std::string&, const std::string& def, const std::vector<std::string>& names) override {
    std::string allowed;
    for (const auto& n : names) allowed += (allowed.empty() ? "" : ", ") + code(n);
    row(k, "choice", code(def), allowed);
  }
  void vector3(const Key& k, Vec3&, Dimension dim, std::optional<Vec3> def) override {
    std::string d = "required";
    if (def) {  // appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "[" + std::string
      d = "[";
      for (int c = 0; c < 3; ++c) d.append(c ? ", " : "").append(number_text((*def)[c], dim));
      d += ']';
    }
    row(k, unit_of(dim, " vector"), d, "");
  }
  void list(const Key& k, std::vector<double>&, Dimension dim) override { row(k, unit_of(dim, " list"), "empty", ""); }
  void section(const Key& k, const std::function<void()>& keys) override { nest(k, "section", "", keys); }
  void sections(const Key& k, std::size_t&, const std::function<void(std::size_t)>& entry) override {
    nest(k, "list of sections", "[]", [&] { entry(0); });
  }
  void derived() override {
    row({"derived", "values the resolved case writes for information; ignored on input", "none"}, "section", "", "");
  }

 private:
  void row(const Key& k, const std::string& unit, const std::string& def, const std::string& range) {
    std::string meaning;
    for (const char* c : conditions_) meaning += (meaning.empty() ? "" : ", ") + code(c);
    if (!meaning.empty()) meaning = "with " + meaning + ": ";
    meaning += k.help;
    std::string escaped;
    for (const char ch : meaning) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
    tables[open_.back()].rows.push_back("| " + code(k.name) + " | " + unit + " | " + (k.default_text ? k.default_text : def) +
                                        " | " + (k.range_text ? k.range_text : range) + " | " + escaped + " |");
    paths.push_back(prefix() + k.name);
  }
  void nest(const Key& k, const char* unit, const char* suffix, const std::function<void()>& keys) {
    row(k, unit, "", "");
    tables.push_back({prefix() + k.name + suffix, k.help, {}});
    open_.push_back(tables.size() - 1);
    keys();
    open_.pop_back();
  }
  std::string prefix() const {
    const std::string& p = tables[open_.back()].path;
    return p.empty() ? "" : p + ".";
  }
  std::vector<std::size_t> open_{0};  // tables being filled, innermost last
  std::vector<const char*> conditions_;
};

Reference walk() {
  Reference r;
  Scene sc;
  visit_case(r, sc);
  return r;
}

}  // namespace

std::string case_keys_markdown() {
  std::string md =
      "# Case keys\n\n"
      "Every key of a case file, printed by `periship keys` from the description the reader and the\n"
      "resolved-case writer share (`src/scene/case_keys.cpp`, `src/scene/ship_keys.cpp`); a test\n"
      "keeps this file equal to it. How values and units are written:\n"
      "[user-guide.md](user-guide.md#values-and-units). Ranges: `(a, b]` excludes a and includes b;\n"
      "\"> 0\" means positive. A key listed `with kind: ...` is read (and accepted) only then.\n";
  for (const auto& t : walk().tables) {
    md += "\n## " + (t.path.empty() ? std::string("Top level") : code(t.path)) + "\n\n" + t.help + "\n\n";
    md += "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
    for (const auto& r : t.rows) md += r + "\n";
  }
  return md;
}

std::vector<std::string> case_key_paths() { return walk().paths; }

}  // namespace periship::scene
