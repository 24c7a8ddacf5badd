# Sourced by the tools' shell scripts: where the periship binary, the case files and the tools
# are. In the source tree (tools/ beside CMakeLists.txt) the script works from the tree's top,
# with ./build/periship; installed (PREFIX/share/periship/tools, docs/user-guide.md#installing)
# it stays in the caller's folder and takes PREFIX/bin/periship. PERISHIP names another binary.
periship_tools_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ -f "$periship_tools_dir/../CMakeLists.txt" ]; then
  cd "$periship_tools_dir/.."
  PERISHIP=${PERISHIP:-./build/periship}
  PERISHIP_CASES=cases
  PERISHIP_TOOLS=tools
else
  PERISHIP=${PERISHIP:-$(cd "$periship_tools_dir/../../.." && pwd)/bin/periship}
  PERISHIP_CASES=$(dirname "$periship_tools_dir")/cases
  PERISHIP_TOOLS=$periship_tools_dir
fi
