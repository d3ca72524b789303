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
// A length that is a whole number of quanta comes out of the division a rounding above it;
// rounding up from it would make pieces that fill a plank exactly overfill it.
constexpr double kDivisionRounding = 1e-6;

std::int64_t quanta_up(double length, double q) {
  return static_cast<std::int64_t>(std::ceil(length / q - kDivisionRounding));
}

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
  const std::int64_t k = kerf > 0 ? quanta_up(kerf, q) : 0;
  p.capacity = static_cast<std::int64_t>(std::floor(stock / q + kDivisionRounding)) + k;
  for (double l : lengths) {
    if (!(l > 0) || !std::isfinite(l)) throw std::invalid_argument("a piece length is not positive");
    p.size.push_back(quanta_up(l, q) + k);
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

// Bin completion: the longest piece left opens the next plank, which is completed by a set
// of the pieces left that fits beside it; the room it leaves unused is waste, and the waste
// of all planks together cannot exceed bins · (L + k) − Σ (l + k). A completion that leaves
// room for one more of the pieces left is skipped (adding that piece does at least as well),
// and pieces of equal length are interchangeable, so only one of them is tried at each choice.
class Search {
 public:
  Search(const Problem& p, long budget) : p_(p), budget_(budget), used_(p.order.size(), false) {}
  // 1: found (planks()), 0: none exists, −1: budget spent.
  int run(int bins) {
    std::int64_t total = 0;
    for (std::int64_t s : p_.size) total += s;
    const std::int64_t slack = static_cast<std::int64_t>(bins) * p_.capacity - total;
    if (slack < 0) return 0;
    return open_plank(bins, slack);
  }
  std::vector<std::vector<int>> planks() const { return found_; }
  long nodes() const { return nodes_; }

 private:
  std::int64_t size(size_t rank) const { return p_.size[p_.order[rank]]; }

  int open_plank(int bins_left, std::int64_t slack) {
    size_t first = 0;
    while (first < used_.size() && used_[first]) ++first;
    if (first == used_.size()) {
      found_ = planks_;
      return 1;
    }
    if (bins_left == 0) return 0;
    used_[first] = true;
    planks_.push_back({p_.order[first]});
    const int r = complete(first + 1, p_.capacity - size(first), bins_left, slack);
    planks_.pop_back();
    used_[first] = false;
    return r;
  }

  // Pieces from rank `from` on may join the open plank, which has `room` left.
  int complete(size_t from, std::int64_t room, int bins_left, std::int64_t slack) {
    if (++nodes_ > budget_) return -1;
    for (size_t j = from; j < used_.size(); ++j) {
      if (used_[j] || size(j) > room) continue;
      if (j > from && !used_[j - 1] && size(j - 1) == size(j)) continue;  // passed over its twin here
      used_[j] = true;
      planks_.back().push_back(p_.order[j]);
      const int r = complete(j + 1, room - size(j), bins_left, slack);
      planks_.back().pop_back();
      used_[j] = false;
      if (r != 0) return r;
    }
    // The plank as it is: maximal (no piece left fits) and within the waste allowed.
    if (room > slack) return 0;
    for (size_t j = used_.size(); j-- > 0;)
      if (!used_[j]) {
        if (size(j) <= room) return 0;
        break;
      }
    return open_plank(bins_left - 1, slack - room);
  }

  const Problem& p_;
  long budget_;
  long nodes_ = 0;
  std::vector<bool> used_;
  std::vector<std::vector<int>> planks_, found_;
};

// Martello and Toth's L2 (stock_nesting.h).
long martello_toth_bound(const Problem& p) {
  const std::int64_t C = p.capacity;
  long best = 0;
  std::vector<std::int64_t> thresholds{0};
  for (std::int64_t s : p.size)
    if (2 * s <= C) thresholds.push_back(s);
  for (std::int64_t K : thresholds) {
    long own = 0, over_half = 0;
    std::int64_t over_half_sum = 0, small_sum = 0;
    for (std::int64_t s : p.size) {
      if (s > C - K) ++own;
      else if (2 * s > C) ++over_half, over_half_sum += s;
      else if (s >= K) small_sum += s;
    }
    const std::int64_t left = small_sum - (over_half * C - over_half_sum);
    best = std::max(best, own + over_half + static_cast<long>(left > 0 ? (left + C - 1) / C : 0));
  }
  return best;
}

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
  n.length_bound = static_cast<long>((total + p.capacity - 1) / p.capacity);
  n.lower_bound = std::max(n.length_bound, martello_toth_bound(p));
  n.optimal = n.first_fit_decreasing == n.lower_bound;
  // Fewer planks, one at a time, until none exists (proved) or the budget is spent.
  for (long bins = n.first_fit_decreasing - 1; !n.optimal && bins >= n.lower_bound; --bins) {
    Search search(p, node_budget - n.nodes);
    const int r = search.run(static_cast<int>(bins));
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
