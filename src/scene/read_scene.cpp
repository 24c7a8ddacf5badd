// Case file -> Scene: the key description (case_keys.cpp) walked with a Section, so every key
// is read with its unit and range, and finish() rejects the rest of each section.
#include <deque>
#include <vector>

#include "scene/case_keys.hpp"
#include "scene/check_scene.hpp"

namespace periship::scene {
namespace {

class Reader : public KeyVisitor {
 public:
  Section* reading() override { return &open_.back(); }
  bool given(const Key& k, bool) override { return at().has(k.name); }
  void quantity(const Key& k, double& v, Dimension dim, std::optional<double> def, Range range) override {
    v = at().quantity(k.name, dim, def, range);
  }
  void integer(const Key& k, std::int64_t& v, std::int64_t def, std::int64_t min, std::int64_t max) override {
    v = at().integer(k.name, def, min, max);
  }
  void flag(const Key& k, bool& v, bool def) override { v = at().flag(k.name, def); }
  void text(const Key& k, std::string& v, const std::string& def) override { v = at().text(k.name, def); }
  void choice(const Key& k, std::string& v, const std::string& def, const std::vector<std::string>& names) override {
    v = at().choice(k.name, def, names);
  }
  void vector3(const Key& k, Vec3& v, Dimension dim, std::optional<Vec3> def) override { v = at().vector3(k.name, dim, def); }
  void list(const Key& k, std::vector<double>& v, Dimension dim) override { v = at().quantity_list(k.name, dim); }
  void section(const Key& k, const std::function<void()>& keys) override { visit(at().child(k.name), keys); }
  void sections(const Key& k, std::size_t& count, const std::function<void(std::size_t)>& entry) override {
    std::vector<Section> entries = at().children(k.name);
    count = entries.size();
    for (std::size_t i = 0; i < entries.size(); ++i) visit(entries[i], [&] { entry(i); });
  }
  void derived() override { at().has_child("derived"); }

  // Visits `keys` in `s`, then refuses any key of s they did not read.
  void visit(Section s, const std::function<void()>& keys) {
    open_.push_back(std::move(s));
    keys();
    open_.back().finish();
    open_.pop_back();
  }

 private:
  Section& at() { return open_.back(); }
  // The sections being read, innermost last; a deque, so that a Section* reading() gave stays
  // valid while children are opened.
  std::deque<Section> open_;
};

Scene build(Section root, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) root.apply_override(o);
  Scene sc;
  sc.file = root.file();
  Reader reader;
  reader.visit(root, [&] {
    visit_case(reader, sc);
    if (sc.ship) {  // one water for ice and ship: its level, and its density unless the ship names one
      sc.ship->water_level = sc.water ? sc.water->level : 0.0;
      if (sc.ship->water_density == 0.0) sc.ship->water_density = sc.water ? sc.water->density : 1000.0;
    }
    check_consistency(root, sc);  // keys of different sections against each other (check_scene.cpp)
  });
  return sc;
}

}  // namespace

Scene read_scene(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return build(Section::load_file(file), overrides);
}
Scene read_scene_string(const std::string& yaml, const std::string& pseudo_file, const std::vector<std::string>& overrides) {
  return build(Section::load_string(yaml, pseudo_file), overrides);
}

}  // namespace periship::scene
