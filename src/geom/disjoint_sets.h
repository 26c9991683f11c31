// The root of an element in a forest of disjoint sets (union-find), halving the path as it goes.
#pragma once

#include <vector>

namespace pinch::geom {

inline int find_root(std::vector<int>& parent, int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

}  // namespace pinch::geom
