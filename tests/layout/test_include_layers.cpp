// The layers of src/, read from the #include lines: a folder includes only itself and the
// folders beneath it, so the layout is the architecture (docs/design.md, "Layers").
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Each folder with the folders it may include. Same-level folders (peri and ship; field and
// forces) do not see each other: the ship knows nothing of the ice, the field nothing of forces.
const std::map<std::string, std::set<std::string>>& allowed() {
  static const std::map<std::string, std::set<std::string>> a = [] {
    std::map<std::string, std::set<std::string>> m;
    m["numerics"] = {};
    m["io"] = {};
    m["peri"] = {"numerics"};
    m["ship"] = {"numerics"};
    m["field"] = {"numerics", "peri"};
    m["forces"] = {"numerics", "peri"};
    m["approx"] = {"numerics", "peri", "forces", "ship"};
    m["coupling"] = {"numerics", "peri", "field", "forces", "ship", "approx"};
    m["scene"] = {"numerics", "peri", "field", "forces", "ship", "approx", "coupling"};
    m["run"] = {"numerics", "io", "peri", "field", "forces", "ship", "approx", "coupling", "scene"};
    m["cli"] = {"numerics", "io", "peri", "field", "forces", "ship", "approx", "coupling", "scene", "run"};
    return m;
  }();
  return a;
}

// The includes of `text` (a file in folder `from`) that reach a folder `from` may not include.
std::vector<std::string> forbidden_includes(const std::string& from, const std::string& text) {
  static const std::regex include(R"re(^\s*#\s*include\s*"([a-z_]+)/[^"]+")re");
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, include)) continue;
    const std::string to = m[1];
    if (to == from) continue;
    const auto it = allowed().find(from);
    if (it == allowed().end() || !it->second.count(to)) out.push_back(line);
  }
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const fs::path src = fs::path(PERISHIP_SOURCE_DIR) / "src";

}  // namespace

TEST(IncludeLayers, EveryFolderOfSrcHasAPlace) {
  int folders = 0;
  for (const auto& d : fs::directory_iterator(src)) {
    if (!d.is_directory()) continue;
    ++folders;
    EXPECT_TRUE(allowed().count(d.path().filename().string())) << d.path() << " is not in the layer table";
  }
  EXPECT_EQ(folders, static_cast<int>(allowed().size()));  // every layer of the table exists
}

TEST(IncludeLayers, NoFolderIncludesALayerAboveIt) {
  int files = 0, includes = 0;
  for (const auto& e : fs::recursive_directory_iterator(src)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".hpp" && ext != ".cpp") continue;
    ++files;
    const std::string from = e.path().parent_path().filename().string();
    const std::string text = read(e.path());
    for (std::size_t at = text.find("#include \""); at != std::string::npos; at = text.find("#include \"", at + 1)) ++includes;
    for (const std::string& line : forbidden_includes(from, text))
      ADD_FAILURE() << fs::relative(e.path(), src).string() << ": " << line;
  }
  EXPECT_GT(files, 100);     // the tree was found and read
  EXPECT_GT(includes, 300);  // and its includes parsed
}

TEST(IncludeLayers, TheCheckCatchesAnIncludeThatReachesUp) {
  // Negative controls: the ship reaching the ice, the PD solid reaching the scene, the field
  // reaching the forces; and includes that are allowed.
  EXPECT_EQ(forbidden_includes("ship", "#include \"peri/bonds.hpp\"\n").size(), 1u);
  EXPECT_EQ(forbidden_includes("peri", "  #include \"scene/scene.hpp\"\n").size(), 1u);
  EXPECT_EQ(forbidden_includes("field", "#include \"forces/water.hpp\"\n").size(), 1u);
  EXPECT_EQ(forbidden_includes("nowhere", "#include \"peri/bonds.hpp\"\n").size(), 1u);
  EXPECT_TRUE(forbidden_includes("coupling", "#include \"forces/water.hpp\"\n#include <vector>\n").empty());
  EXPECT_TRUE(forbidden_includes("peri", "#include \"peri/bonds.hpp\"\n").empty());
}
