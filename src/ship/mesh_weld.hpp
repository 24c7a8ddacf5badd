#pragma once
// Joins corners with identical coordinates into one vertex (-0 and +0 count as equal).
#include <map>
#include <tuple>

#include "ship/hull_mesh.hpp"

namespace periship::ship {

class VertexWelder {
 public:
  explicit VertexWelder(HullMesh& mesh) : mesh_(mesh) {}
  int index(const Vec3& p) {
    const auto key = std::make_tuple(p.x() + 0.0, p.y() + 0.0, p.z() + 0.0);  // + 0.0 turns -0 into +0
    const auto [it, fresh] = map_.emplace(key, static_cast<int>(mesh_.vertices.size()));
    if (fresh) mesh_.vertices.push_back(p);
    return it->second;
  }

 private:
  HullMesh& mesh_;
  std::map<std::tuple<double, double, double>, int> map_;
};

}  // namespace periship::ship
