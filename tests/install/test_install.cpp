// The installed tree and the Debian package (ctest -L install; docs/user-guide.md#installing).
// `cmake --install` into a temp prefix must give the layout the guide describes: the binary in
// bin/, every case file and mesh of cases/ in share/periship/cases, the user's tools (and not
// the build's) in share/periship/tools, the docs with their links between them intact. From a
// folder outside the source tree, the installed binary checks and runs an installed case that
// names a mesh beside it, to the bits of the build's binary on the source case
// (tools/compare_runs.py, itself installed), and the installed scripts write into the
// caller's folder, not the prefix. The package that `cpack -G DEB` makes holds the same tree
// under /usr, depends on the runtime packages of the libraries periship links and of the
// Python tools, and runs from a root unpacked with `dpkg -x`.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "run/cli_support.hpp"

namespace fs = std::filesystem;
using namespace periship::test;

namespace {

const fs::path source_dir = PERISHIP_SOURCE_DIR;

// A path for the shell. Appended piece by piece: "'" + s + "'" trips g++ 12's false -Wrestrict.
std::string quoted(const fs::path& p) {
  std::string q = "'";
  q += p.string();
  q += '\'';
  return q;
}

// The prefix `cmake --install` filled, once per test process.
const fs::path& prefix() {
  static const fs::path p = [] {
    const fs::path dir = fresh_dir("install_prefix");
    const Outcome o = run_command(std::string(PERISHIP_CMAKE) + " --install " + quoted(PERISHIP_BUILD_DIR) + " --prefix " +
                                  quoted(dir));
    EXPECT_EQ(o.exit_code, 0) << o.output;
    return dir;
  }();
  return p;
}

// The files under `root`, as paths relative to it.
std::set<std::string> files_under(const fs::path& root) {
  std::set<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out.insert(fs::relative(e.path(), root).string());
  return out;
}

bool executable(const fs::path& p) { return ::access(p.c_str(), X_OK) == 0; }

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* const kCase = "coupling/floe_impact.yaml";  // its hull is flat_bow.obj, beside it
const char* const kShortRun = " --set solver.end_time=0.02 --threads 1 --quiet";

}  // namespace

TEST(Install, PutsTheBinaryCasesToolsAndDocsWhereTheGuideSays) {
  const fs::path& p = prefix();
  EXPECT_TRUE(executable(p / "bin/periship"));
  // Every file of cases/, meshes too, byte for byte the same size.
  const auto cases = files_under(source_dir / "cases");
  EXPECT_EQ(files_under(p / "share/periship/cases"), cases);
  EXPECT_TRUE(cases.count("coupling/flat_bow.obj"));
  for (const auto& c : cases)
    EXPECT_EQ(fs::file_size(p / "share/periship/cases" / c), fs::file_size(source_dir / "cases" / c)) << c;
  // The Python tools and the run scripts, runnable; the build's and the repository's own scripts not.
  const fs::path tools = p / "share/periship/tools";
  std::size_t python_tools = 0;
  for (const auto& e : fs::directory_iterator(source_dir / "tools"))
    if (e.path().extension() == ".py") {
      ++python_tools;
      EXPECT_TRUE(executable(tools / e.path().filename())) << e.path().filename();
    }
  EXPECT_GE(python_tools, 10u);
  for (const char* s : {"run_paper_cases.sh", "run_free_running.sh", "measure_scaling.sh"})
    EXPECT_TRUE(executable(tools / s)) << s;
  EXPECT_TRUE(fs::exists(tools / "locate.sh"));
  for (const char* s : {"install_deps.sh", "run_demo.sh", "test.sh", "test_sanitizers.sh", "test_portable.sh", "format.sh"})
    EXPECT_FALSE(fs::exists(tools / s)) << s;
  EXPECT_FALSE(fs::exists(p / "bin/compare_runs.py"));
  // The docs: each link from README.md, CHANGELOG.md or docs/*.md to a file among them (the
  // pictures and data too) resolves in the installed copy as in the source tree.
  const fs::path doc = p / "share/doc/periship";
  std::vector<fs::path> pages = {"README.md", "CHANGELOG.md"};
  for (const auto& e : fs::directory_iterator(source_dir / "docs"))
    if (e.path().extension() == ".md") pages.push_back(fs::relative(e.path(), source_dir));
  const std::regex link(R"(\]\(([^)#\s]+)(#[^)]*)?\))");
  std::size_t links = 0;
  for (const auto& page : pages) {
    ASSERT_TRUE(fs::exists(doc / page)) << page;
    const std::string text = read(source_dir / page);
    for (std::sregex_iterator m(text.begin(), text.end(), link), end; m != end; ++m) {
      const std::string target = (*m)[1];
      if (target.find("://") != std::string::npos) continue;
      const fs::path in_source = (source_dir / page.parent_path() / target).lexically_normal();
      const std::string rel = fs::relative(in_source, source_dir).string();
      const bool among_docs = rel == "README.md" || rel == "CHANGELOG.md" || rel.rfind("docs/", 0) == 0;
      if (!among_docs || !fs::exists(in_source)) continue;
      ++links;
      EXPECT_TRUE(fs::exists(doc / page.parent_path() / target)) << page << " -> " << target;
    }
  }
  EXPECT_GE(links, 20u);
}

TEST(Install, TheInstalledBinaryRunsAnInstalledCaseOutsideTheSourceTreeToTheBuildsBits) {
  const fs::path& p = prefix();
  const fs::path work = fresh_dir("install_work");
  fs::create_directories(work);
  const std::string bin = quoted(p / "bin/periship");
  const std::string installed_case = quoted(p / "share/periship/cases" / kCase);
  const std::string in_work = "cd " + quoted(work) + " && ";
  const Outcome check = run_command(in_work + bin + " check " + installed_case);
  ASSERT_EQ(check.exit_code, 0) << check.output;
  // The mesh's relative path resolves beside the installed case.
  EXPECT_NE(check.output.find("path: " + (p / "share/periship/cases/coupling/flat_bow.obj").string()), std::string::npos)
      << check.output;
  EXPECT_EQ(check.output.find(source_dir.string()), std::string::npos) << check.output;
  const Outcome run = run_command(in_work + bin + " run " + installed_case + " --out installed_run" + kShortRun);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // end_time / dt = 0.02 s / 0.108 ms: 186 steps (a run that stopped at once would also compare equal).
  EXPECT_GT(summary_value(work / "installed_run", "steps"), 100.0);
  const fs::path reference = work / "build_run";
  const Outcome ref = run_periship("run " + quoted(source_dir / "cases" / kCase) + " --out " + quoted(reference) + kShortRun);
  ASSERT_EQ(ref.exit_code, 0) << ref.output;
  const Outcome same = run_command(in_work + quoted(p / "share/periship/tools/compare_runs.py") + " installed_run " +
                                   quoted(reference));
  EXPECT_EQ(same.exit_code, 0) << same.output;
  // An installed plot tool draws the installed run.
  const Outcome plot = run_command(in_work + quoted(p / "share/periship/tools/plot_coupling.py") + " installed_run");
  EXPECT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_GT(fs::file_size(work / "installed_run/coupling.png"), 1000u);
}

TEST(Install, TheInstalledPaperScriptWritesIntoTheCallersFolder) {
  const fs::path& p = prefix();
  const auto before = files_under(p);
  const fs::path work = fresh_dir("install_script");
  fs::create_directories(work);
  const char* const name = "5_2_concentration60_10m2_3kn";
  // PERISHIP from the environment would name another binary: the script must find its own.
  const Outcome o = run_command("cd " + quoted(work) + " && env -u PERISHIP bash " +
                                quoted(p / "share/periship/tools/run_paper_cases.sh") + " out " + name +
                                " -- --set solver.end_time=0.001 --threads 1");
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_GT(summary_value(work / "out" / name, "steps"), 0.0);
  EXPECT_NE(read(work / "out/paper_cases.md").find(name), std::string::npos);
  EXPECT_TRUE(fs::exists(work / "out/paper_cases.png"));
  EXPECT_EQ(files_under(p), before);
}

TEST(Install, TheDebianPackageHoldsTheTreeUnderUsrAndDependsOnTheRuntimePackages) {
  const fs::path out = fresh_dir("install_deb");
  const Outcome pack = run_command(std::string(PERISHIP_CPACK) + " -G DEB --config " +
                                   quoted(fs::path(PERISHIP_BUILD_DIR) / "CPackConfig.cmake") + " -B " + quoted(out));
  ASSERT_EQ(pack.exit_code, 0) << pack.output;
  fs::path deb;
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".deb") deb = e.path();
  ASSERT_FALSE(deb.empty()) << pack.output;
  const Outcome depends = run_command("dpkg-deb -f " + quoted(deb) + " Depends");
  ASSERT_EQ(depends.exit_code, 0) << depends.output;
  // Debian 12's packages of the shared libraries periship links (dpkg-shlibdeps) and of the
  // Python modules the tools import.
  std::set<std::string> names;  // "libc6 (>= 2.34), python3" -> libc6, python3
  std::istringstream list(depends.output);
  for (std::string item; std::getline(list, item, ',');) {
    std::istringstream words(item);
    std::string name;
    words >> name;
    names.insert(name);
  }
  for (const char* pkg : {"libyaml-cpp0.7", "libhdf5-103-1", "libbullet3.24", "libgomp1", "libstdc++6", "libc6",
                          "python3-matplotlib", "python3-h5py", "python3-numpy", "python3-yaml"})
    EXPECT_TRUE(names.count(pkg)) << pkg << " not in " << depends.output;
  const Outcome contents = run_command("dpkg-deb -c " + quoted(deb));
  ASSERT_EQ(contents.exit_code, 0) << contents.output;
  for (const char* f : {"./usr/bin/periship", "./usr/share/periship/cases/coupling/flat_bow.obj",
                        "./usr/share/periship/tools/plot_coupling.py", "./usr/share/periship/tools/locate.sh",
                        "./usr/share/doc/periship/README.md", "./usr/share/doc/periship/docs/user-guide.md"})
    EXPECT_NE(contents.output.find(std::string(f) + "\n"), std::string::npos) << f;
  const fs::path root = out / "root";
  const Outcome unpack = run_command("dpkg -x " + quoted(deb) + " " + quoted(root));
  ASSERT_EQ(unpack.exit_code, 0) << unpack.output;
  const Outcome check = run_command(quoted(root / "usr/bin/periship") + " check " +
                                    quoted(root / "usr/share/periship/cases" / kCase));
  EXPECT_EQ(check.exit_code, 0) << check.output;
}
