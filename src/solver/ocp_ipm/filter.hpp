#pragma once
// The filter of Ipopt's line search (Waechter & Biegler 2006, section 2.3): pairs of constraint
// violation theta and barrier objective phi that a trial point must improve on in one of the two.
// Capacity fixed at construction (the filter is reset at every barrier update).
#include <vector>

namespace codrive::solver {

class Filter {
 public:
  explicit Filter(int capacity = 1000) { entries_.reserve(capacity); }
  void clear() { entries_.clear(); }
  /// Acceptable to the filter: better in theta or in phi than every entry.
  bool acceptable(double theta, double phi) const;
  /// Adds (theta, phi), dropping the entries it dominates.
  void add(double theta, double phi);
  int size() const { return static_cast<int>(entries_.size()); }

 private:
  struct Entry {
    double theta, phi;
  };
  std::vector<Entry> entries_;
};

}  // namespace codrive::solver
