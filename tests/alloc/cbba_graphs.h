// Seeded random connected communication graphs for the CBBA tests, symmetric (i hears k
// exactly when k hears i).
#pragma once

#include <vector>

#include "alloc/cbba_runner.h"
#include "core/rng.h"

namespace garcia::alloc::testing {

inline void link(Adjacency& g, int a, int b) {
  g[static_cast<std::size_t>(a)][static_cast<std::size_t>(b)] = 1;
  g[static_cast<std::size_t>(b)][static_cast<std::size_t>(a)] = 1;
}

inline Adjacency empty_graph(int n) {
  return Adjacency(static_cast<std::size_t>(n), std::vector<char>(static_cast<std::size_t>(n), 0));
}

// A random spanning tree (each agent joins a random earlier one, in a random order) plus
// each other pair with probability `extra`: connected, diameter anywhere from 1 to n-1.
inline Adjacency random_connected_graph(Rng& rng, int n, double extra) {
  Adjacency g = empty_graph(n);
  std::vector<int> order(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) order[static_cast<std::size_t>(i)] = i;
  for (int i = n - 1; i > 0; --i)
    std::swap(order[static_cast<std::size_t>(i)],
              order[static_cast<std::size_t>(rng.uniform_int(0, i))]);
  for (int k = 1; k < n; ++k)
    link(g, order[static_cast<std::size_t>(k)],
         order[static_cast<std::size_t>(rng.uniform_int(0, k - 1))]);
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b)
      if (rng.uniform() < extra) link(g, a, b);
  return g;
}

}  // namespace garcia::alloc::testing
