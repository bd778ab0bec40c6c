// A sorted set of disjoint closed intervals (namespace gestalt::internal), lecture 6.2.1,
// algorithm 6.10 "Einfügen und Verschmelzen" with data structure I (an array): Insert finds
// the first and last touched interval by binary search (O(log g)) and replaces the run by
// one merged interval (O(g) moves), so k insertions cost O(k g) for at most g intervals.
// Used for the covered parameter ranges of an edge in hidden-line removal.
#pragma once

#include <algorithm>
#include <utility>
#include <vector>

namespace gestalt::internal {

class IntervalSet {
 public:
  // Adds [lo, hi] (ignored when hi < lo), merging every interval it overlaps or touches.
  void Insert(double lo, double hi) {
    if (!(hi >= lo)) return;
    // First interval whose end reaches lo, and first interval that starts after hi.
    auto first = std::lower_bound(items_.begin(), items_.end(), lo,
                                  [](const Interval& i, double v) { return i.second < v; });
    auto last = std::upper_bound(first, items_.end(), hi,
                                 [](double v, const Interval& i) { return v < i.first; });
    if (first != last) {
      lo = std::min(lo, first->first);
      hi = std::max(hi, (last - 1)->second);
      *first = {lo, hi};
      items_.erase(first + 1, last);
    } else {
      items_.insert(first, {lo, hi});
    }
  }
  // True when [lo, hi] lies inside one interval of the set.
  bool Covers(double lo, double hi) const {
    auto it = std::lower_bound(items_.begin(), items_.end(), lo,
                               [](const Interval& i, double v) { return i.second < v; });
    return it != items_.end() && it->first <= lo && hi <= it->second;
  }
  void Clear() { items_.clear(); }
  bool Empty() const { return items_.empty(); }
  const std::vector<std::pair<double, double>>& Intervals() const { return items_; }

 private:
  using Interval = std::pair<double, double>;
  std::vector<Interval> items_;  // ascending, disjoint, non-touching
};

}  // namespace gestalt::internal
