// One-dimensional bin packing for the stock (stock_nesting.h): first-fit decreasing, then an
// exact depth-first search with symmetry and waste pruning, in integer arithmetic.
#include "output/sheets/stock_nesting.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace straightstrip {
namespace {

// Lengths in units of L / kQuanta: integers, so that "fits" is decided exactly.
constexpr double kQuanta = 1e9;

struct Problem {
  std::vector<std::int64_t> size;  // per piece, l + k, rounded up; sorted decreasing via `order`
  std::vector<int> order;          // piece indices by decreasing size
  std::int64_t capacity = 0;       // L + k, L rounded down
};

Problem integer_problem(const std::vector<double>& lengths, double stock, double kerf) {
  if (!(stock > 0) || !(kerf >= 0) || !std::isfinite(stock) || !std::isfinite(kerf))
    throw std::invalid_argument("the stock length must be positive and the kerf not negative");
  const double q = stock / kQuanta;
  Problem p;
  const auto k = static_cast<std::int64_t>(std::ceil(kerf / q));
  p.capacity = static_cast<std::int64_t>(std::floor(stock / q)) + k;
  for (double l : lengths) {
    if (!(l > 0) || !std::isfinite(l)) throw std::invalid_argument("a piece length is not positive");
    p.size.push_back(static_cast<std::int64_t>(std::ceil(l / q)) + k);
    if (p.size.back() > p.capacity) throw std::invalid_argument("a piece is longer than the stock");
  }
  p.order.resize(lengths.size());
  std::iota(p.order.begin(), p.order.end(), 0);
  std::stable_sort(p.order.begin(), p.order.end(), [&](int a, int b) { return p.size[a] > p.size[b]; });
  return p;
}

std::vector<std::vector<int>> ffd(const Problem& p) {
  std::vector<std::vector<int>> planks;
  std::vector<std::int64_t> room;
  for (int i : p.order) {
    size_t b = 0;
    while (b < room.size() && room[b] < p.size[i]) ++b;
    if (b == room.size()) planks.emplace_back(), room.push_back(p.capacity);
    planks[b].push_back(i);
    room[b] -= p.size[i];
  }
  return planks;
}

// Depth-first search for a packing into at most `bins` planks.
class Search {
 public:
  Search(const Problem& p, int bins, long budget) : p_(p), bins_(bins), budget_(budget) {
    suffix_.assign(p.order.size() + 1, 0);
    for (size_t i = p.order.size(); i-- > 0;) suffix_[i] = suffix_[i + 1] + p.size[p.order[i]];
  }
  // 1: found (planks()), 0: none exists, −1: budget spent.
  int run() {
    const int r = place(0);
    return r;
  }
  std::vector<std::vector<int>> planks() const { return found_; }
  long nodes() const { return nodes_; }

 private:
  int place(size_t i) {
    if (i == p_.order.size()) {
      found_ = assigned_;
      return 1;
    }
    if (++nodes_ > budget_) return -1;
    const std::int64_t smallest = p_.size[p_.order.back()];
    std::int64_t usable = static_cast<std::int64_t>(bins_ - room_.size()) * p_.capacity;
    for (std::int64_t r : room_)
      if (r >= smallest) usable += r;
    if (usable < suffix_[i]) return 0;
    const int piece = p_.order[i];
    const std::int64_t s = p_.size[piece];
    bool spent = false;
    for (size_t b = 0; b <= room_.size() && b < static_cast<size_t>(bins_); ++b) {
      const bool fresh = b == room_.size();
      if (!fresh && room_[b] < s) continue;
      bool same = false;  // a plank with the same room as one tried already leads nowhere new
      for (size_t c = 0; c < b && !fresh; ++c) same = same || room_[c] == room_[b];
      if (same) continue;
      if (fresh) room_.push_back(p_.capacity), assigned_.emplace_back();
      room_[b] -= s;
      assigned_[b].push_back(piece);
      const int r = place(i + 1);
      room_[b] += s;
      assigned_[b].pop_back();
      if (fresh) room_.pop_back(), assigned_.pop_back();
      if (r == 1) return 1;
      spent = spent || r < 0;
      if (spent) return -1;
    }
    return 0;
  }

  const Problem& p_;
  int bins_;
  long budget_;
  long nodes_ = 0;
  std::vector<std::int64_t> suffix_, room_;
  std::vector<std::vector<int>> assigned_, found_;
};

}  // namespace

std::vector<std::vector<int>> first_fit_decreasing(const std::vector<double>& lengths, double stock, double kerf) {
  return ffd(integer_problem(lengths, stock, kerf));
}

Nesting nest_stock(const std::vector<double>& lengths, double stock, double kerf, long node_budget) {
  const Problem p = integer_problem(lengths, stock, kerf);
  Nesting n;
  n.planks = ffd(p);
  n.first_fit_decreasing = static_cast<long>(n.planks.size());
  const std::int64_t total = std::accumulate(p.size.begin(), p.size.end(), std::int64_t{0});
  n.lower_bound = static_cast<long>((total + p.capacity - 1) / p.capacity);
  n.optimal = n.first_fit_decreasing == n.lower_bound;
  // Fewer planks, one at a time, until none exists (proved) or the budget is spent.
  for (long bins = n.first_fit_decreasing - 1; !n.optimal && bins >= n.lower_bound; --bins) {
    Search search(p, static_cast<int>(bins), node_budget - n.nodes);
    const int r = search.run();
    n.nodes += search.nodes();
    if (r == 1) {
      n.planks = search.planks();
      n.optimal = bins == n.lower_bound;
    } else {
      n.optimal = r == 0;
      break;
    }
  }
  return n;
}

}  // namespace straightstrip
