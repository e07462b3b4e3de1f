// Prob0 / Prob1 graph pre-computation (graph.hpp).
#include "pdbt/prob/graph.hpp"

#include <deque>

namespace pdbt::prob {
namespace {

bool hits(const Edge& e, std::uint32_t target) {
  return (e.labels & target) != 0;
}

// Per state, the choices (of any state) with an edge to it that does not hit the target.
struct Predecessors {
  std::vector<std::size_t> begin;
  std::vector<std::size_t> choice;
  Predecessors(const Chain& chain, std::uint32_t target) : begin(chain.states() + 1, 0) {
    for (const Edge& e : chain.edges) {
      if (e.target != kEnd && !hits(e, target)) ++begin[static_cast<std::size_t>(e.target) + 1];
    }
    for (std::size_t s = 0; s < chain.states(); ++s) begin[s + 1] += begin[s];
    choice.resize(begin.back());
    std::vector<std::size_t> fill(begin.begin(), begin.end() - 1);
    for (std::size_t c = 0; c < chain.choices(); ++c) {
      for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
        if (e->target != kEnd && !hits(*e, target))
          choice[fill[static_cast<std::size_t>(e->target)]++] = c;
      }
    }
  }
};

// States that reach `from` backwards through predecessor choices (any choice, any edge).
StateSet backward_reach(const Chain& chain, const Predecessors& pred,
                        const std::vector<int>& source, StateSet reached) {
  std::deque<std::size_t> queue;
  for (std::size_t s = 0; s < reached.size(); ++s) {
    if (reached[s]) queue.push_back(s);
  }
  while (!queue.empty()) {
    const std::size_t t = queue.front();
    queue.pop_front();
    for (std::size_t i = pred.begin[t]; i < pred.begin[t + 1]; ++i) {
      const auto s = static_cast<std::size_t>(source[pred.choice[i]]);
      if (!reached[s]) {
        reached[s] = 1;
        queue.push_back(s);
      }
    }
  }
  (void)chain;
  return reached;
}

StateSet complement(StateSet set) {
  for (char& m : set) m = !m;
  return set;
}

}  // namespace

std::vector<int> choice_sources(const Chain& chain) {
  std::vector<int> source(chain.choices());
  for (std::size_t s = 0; s < chain.states(); ++s) {
    for (std::size_t c = chain.first_choice(s); c < chain.end_choice(s); ++c)
      source[c] = static_cast<int>(s);
  }
  return source;
}

StateSet prob0_max(const Chain& chain, std::uint32_t target) {
  const auto source = choice_sources(chain);
  StateSet start(chain.states(), 0);
  for (std::size_t c = 0; c < chain.choices(); ++c) {
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
      if (hits(*e, target)) start[static_cast<std::size_t>(source[c])] = 1;
    }
  }
  return complement(backward_reach(chain, Predecessors(chain, target), source, std::move(start)));
}

StateSet prob0_min(const Chain& chain, std::uint32_t target) {
  // Greatest fixpoint: a state stays while one of its choices hits nothing and stays inside.
  const auto source = choice_sources(chain);
  const Predecessors pred(chain, target);
  std::vector<int> bad(chain.choices(), 0);  // per choice: edges that hit or leave the set
  std::vector<int> good(chain.states(), 0);  // per state: choices with no bad edge
  for (std::size_t c = 0; c < chain.choices(); ++c) {
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) bad[c] += hits(*e, target);
    if (!bad[c]) ++good[static_cast<std::size_t>(source[c])];
  }
  StateSet in(chain.states(), 1);
  std::deque<std::size_t> removed;
  for (std::size_t s = 0; s < chain.states(); ++s) {
    if (!good[s]) {
      in[s] = 0;
      removed.push_back(s);
    }
  }
  while (!removed.empty()) {
    const std::size_t t = removed.front();
    removed.pop_front();
    for (std::size_t i = pred.begin[t]; i < pred.begin[t + 1]; ++i) {
      const std::size_t c = pred.choice[i];
      const auto s = static_cast<std::size_t>(source[c]);
      if (bad[c]++ == 0 && --good[s] == 0 && in[s]) {
        in[s] = 0;
        removed.push_back(s);
      }
    }
  }
  return in;
}

StateSet prob1_min(const Chain& chain, std::uint32_t target) {
  // Pmin < 1 iff some path reaches a state that can avoid the target for ever, or ends the
  // run without hitting it.
  const auto source = choice_sources(chain);
  StateSet escape = prob0_min(chain, target);
  for (std::size_t c = 0; c < chain.choices(); ++c) {
    for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
      if (e->target == kEnd && !hits(*e, target)) escape[static_cast<std::size_t>(source[c])] = 1;
    }
  }
  return complement(backward_reach(chain, Predecessors(chain, target), source, std::move(escape)));
}

StateSet prob1_max(const Chain& chain, std::uint32_t target) {
  const auto source = choice_sources(chain);
  const Predecessors pred(chain, target);
  StateSet u = complement(prob0_max(chain, target));
  while (true) {
    // Choices that stay in u (every edge hits the target or leads into u).
    std::vector<char> stays(chain.choices(), 1), hit(chain.choices(), 0);
    for (std::size_t c = 0; c < chain.choices(); ++c) {
      for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
        if (hits(*e, target))
          hit[c] = 1;
        else if (e->target == kEnd || !u[static_cast<std::size_t>(e->target)])
          stays[c] = 0;
      }
    }
    StateSet r(chain.states(), 0);
    std::deque<std::size_t> queue;
    for (std::size_t c = 0; c < chain.choices(); ++c) {
      const auto s = static_cast<std::size_t>(source[c]);
      if (stays[c] && hit[c] && !r[s]) {
        r[s] = 1;
        queue.push_back(s);
      }
    }
    while (!queue.empty()) {
      const std::size_t t = queue.front();
      queue.pop_front();
      for (std::size_t i = pred.begin[t]; i < pred.begin[t + 1]; ++i) {
        const std::size_t c = pred.choice[i];
        const auto s = static_cast<std::size_t>(source[c]);
        if (stays[c] && u[s] && !r[s]) {
          r[s] = 1;
          queue.push_back(s);
        }
      }
    }
    if (r == u) return u;
    u = std::move(r);
  }
}

}  // namespace pdbt::prob
