#pragma once
/// \file
/// Seeded random networks for property tests.

#include <random>
#include <string>
#include <vector>

#include "network/netlist.h"
#include "network/sp_network.h"

namespace hisnet::testing {

/// A random series-parallel network of `n` elements of random kinds with distinct names.
inline SpNetwork random_sp_network(std::mt19937_64& rng, int n) {
  int counter = 0;
  auto leaf = [&]() {
    const char kinds[] = {'R', 'I', 'C'};
    const char k = kinds[std::uniform_int_distribution<int>(0, 2)(rng)];
    return SpNetwork::element(std::string(1, k) + std::to_string(++counter));
  };
  std::vector<SpNetwork> pool;
  for (int i = 0; i < n; ++i) pool.push_back(leaf());
  while (pool.size() > 1) {
    std::uniform_int_distribution<size_t> pick(0, pool.size() - 1);
    size_t a = pick(rng), b = pick(rng);
    while (b == a) b = pick(rng);
    SpNetwork x = pool[a], y = pool[b];
    if (a < b) std::swap(a, b);
    pool.erase(pool.begin() + static_cast<long>(a));
    pool.erase(pool.begin() + static_cast<long>(b));
    pool.push_back(std::bernoulli_distribution(0.5)(rng) ? SpNetwork::series({x, y})
                                                         : SpNetwork::parallel({x, y}));
  }
  return pool.front();
}

/// A random connected multi-port network: `nodes` internal nodes plus the reference, `elements`
/// elements (≥ nodes + 1, every node joined to at least two elements), `ports` ports.
inline Netlist random_multiport(std::mt19937_64& rng, int nodes, int elements, int ports) {
  const char kinds[] = {'R', 'I', 'C'};
  Netlist net;
  std::vector<std::string> names;
  names.push_back("0");
  for (int i = 1; i <= nodes; ++i) names.push_back("n" + std::to_string(i));
  int counter = 0;
  auto add = [&](int a, int b) {
    NetlistElement e;
    const char k = kinds[std::uniform_int_distribution<int>(0, 2)(rng)];
    e.name = std::string(1, k) + std::to_string(++counter);
    e.kind = kind_of_element_name(e.name);
    e.node_a = names[static_cast<size_t>(a)];
    e.node_b = names[static_cast<size_t>(b)];
    e.parameter = e.name;
    net.add_element(e);
  };
  // A spanning chain through random order, closed back to the reference: every node degree 2.
  std::vector<int> order;
  for (int i = 1; i <= nodes; ++i) order.push_back(i);
  std::shuffle(order.begin(), order.end(), rng);
  int prev = 0;
  for (int v : order) {
    add(prev, v);
    prev = v;
  }
  add(prev, 0);
  std::uniform_int_distribution<int> node(0, nodes);
  while (counter < elements) {
    const int a = node(rng), b = node(rng);
    if (a != b) add(a, b);
  }
  for (int p = 0; p < ports; ++p) {
    NetlistPort port;
    port.name = "P" + std::to_string(p + 1);
    const int a = std::uniform_int_distribution<int>(1, nodes)(rng);
    int b = node(rng);
    if (b == a) b = 0;
    port.node_pos = names[static_cast<size_t>(a)];
    port.node_neg = names[static_cast<size_t>(b)];
    net.add_port(port);
  }
  net.validate();
  return net;
}

}  // namespace hisnet::testing
