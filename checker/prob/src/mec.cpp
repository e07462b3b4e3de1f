// Maximal end components (solvers.hpp): strongly connected components of the graph of the
// choices that stay inside, refined until every kept choice stays inside its component.
#include <algorithm>

#include "solvers.hpp"

namespace pdbt::prob::detail {
namespace {

// Iterative Tarjan over the states with alive choices; component per state, -1 when dead.
std::vector<int> components(const Chain& chain, const std::vector<char>& state_alive,
                            const std::vector<char>& choice_alive, int& count) {
  const std::size_t n = chain.states();
  std::vector<std::vector<std::size_t>> succ(n);
  for (std::size_t s = 0; s < n; ++s) {
    if (!state_alive[s]) continue;
    for (std::size_t c = chain.first_choice(s); c < chain.end_choice(s); ++c) {
      if (!choice_alive[c]) continue;
      for (const Edge* e = chain.begin(c); e != chain.end(c); ++e) {
        const auto t = static_cast<std::size_t>(e->target);
        if (state_alive[t]) succ[s].push_back(t);
      }
    }
  }
  std::vector<int> comp(n, -1), low(n, 0), order(n, -1);
  std::vector<char> on_stack(n, 0);
  std::vector<std::size_t> stack;
  std::vector<std::pair<std::size_t, std::size_t>> call;  // (state, next successor)
  int next = 0;
  count = 0;
  auto enter = [&](std::size_t s) {
    order[s] = low[s] = next++;
    stack.push_back(s);
    on_stack[s] = 1;
    call.emplace_back(s, 0);
  };
  for (std::size_t root = 0; root < n; ++root) {
    if (!state_alive[root] || order[root] >= 0) continue;
    enter(root);
    while (!call.empty()) {
      auto& [s, i] = call.back();
      if (i < succ[s].size()) {
        const std::size_t t = succ[s][i++];
        if (order[t] < 0)
          enter(t);
        else if (on_stack[t])
          low[s] = std::min(low[s], order[t]);
        continue;
      }
      const std::size_t done = s;
      call.pop_back();
      if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
      if (low[done] != order[done]) continue;
      while (true) {
        const std::size_t t = stack.back();
        stack.pop_back();
        on_stack[t] = 0;
        comp[t] = count;
        if (t == done) break;
      }
      ++count;
    }
  }
  return comp;
}

}  // namespace

std::vector<int> maximal_end_components(const Chain& chain, std::uint32_t target,
                                        const StateSet& alive, int& count) {
  std::vector<char> state_alive(alive.begin(), alive.end());
  std::vector<char> choice_alive(chain.choices(), 0);
  for (std::size_t s = 0; s < chain.states(); ++s) {
    if (!state_alive[s]) continue;
    for (std::size_t c = chain.first_choice(s); c < chain.end_choice(s); ++c) {
      choice_alive[c] = std::all_of(chain.begin(c), chain.end(c), [&](const Edge& e) {
        return !(e.labels & target) && e.target != kEnd &&
               alive[static_cast<std::size_t>(e.target)];
      });
    }
  }
  while (true) {
    std::vector<int> comp = components(chain, state_alive, choice_alive, count);
    bool changed = false;
    for (std::size_t s = 0; s < chain.states(); ++s) {
      if (!state_alive[s]) continue;
      bool any = false;
      for (std::size_t c = chain.first_choice(s); c < chain.end_choice(s); ++c) {
        if (!choice_alive[c]) continue;
        const bool inside = std::all_of(chain.begin(c), chain.end(c), [&](const Edge& e) {
          return state_alive[static_cast<std::size_t>(e.target)] &&
                 comp[static_cast<std::size_t>(e.target)] == comp[s];
        });
        if (!inside) {
          choice_alive[c] = 0;
          changed = true;
        }
        any = any || inside;
      }
      if (!any) {
        state_alive[s] = 0;
        changed = true;
      }
    }
    if (!changed) {
      for (std::size_t s = 0; s < chain.states(); ++s) {
        if (!state_alive[s]) comp[s] = -1;
      }
      return comp;
    }
  }
}

}  // namespace pdbt::prob::detail
