// Per-particle lists of partners kept symmetric (j in i's list exactly when i is in j's), in
// fixed-capacity slots that double when one fills: the engine's explicit step state (the
// partners inside each particle's step) and its neighbour lists.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "particles/huge_pages.hpp"

namespace freecool::particles {

// `Count` bounds the length of one list (its maximum is the largest capacity allowed).
template <class Count>
class PairLists {
 public:
  PairLists() = default;
  PairLists(std::int64_t particles, int capacity, const char* what)
      : capacity_(capacity), particles_(particles), what_(what) {
    reserve_on_huge_pages(slots_, std::size_t(particles) * capacity_);
    slots_.assign(std::size_t(particles) * capacity_, -1);
    count_.assign(std::size_t(particles), 0);
  }

  const std::int32_t* begin(std::int32_t i) const { return slots_.data() + std::size_t(i) * capacity_; }
  int size(std::int32_t i) const { return count_[i]; }
  int capacity() const { return capacity_; }

  // No early exit: the trip count is the same for every lookup of one particle (predictable),
  // where an exit at the match is not.
  bool contains(std::int32_t i, std::int32_t j) const {
    const std::int32_t* list = begin(i);
    const int n = count_[i];
    bool found = false;
    for (int k = 0; k < n; ++k) found |= list[k] == j;
    return found;
  }

  void add(std::int32_t i, std::int32_t j) {  // both directions
    while (count_[i] >= capacity_ || count_[j] >= capacity_) grow();
    slots_[std::size_t(i) * capacity_ + count_[i]++] = j;
    slots_[std::size_t(j) * capacity_ + count_[j]++] = i;
  }

  void remove(std::int32_t i, std::int32_t j) {  // both directions
    remove_one(i, j);
    remove_one(j, i);
  }

  // One direction only (the caller keeps the lists symmetric): i's own list becomes
  // list[0..n), j enters or leaves i's list.
  void set_own(std::int32_t i, const std::int32_t* list, int n) {
    while (n > capacity_) grow();
    std::int32_t* own = slots_.data() + std::size_t(i) * capacity_;
    std::copy_n(list, n, own);
    std::fill(own + n, own + std::max(n, int(count_[i])), -1);
    count_[i] = Count(n);
  }
  void add_one(std::int32_t i, std::int32_t j) {
    while (count_[i] >= capacity_) grow();
    slots_[std::size_t(i) * capacity_ + count_[i]++] = j;
  }
  void remove_one(std::int32_t i, std::int32_t j) {
    std::int32_t* list = slots_.data() + std::size_t(i) * capacity_;
    const int n = count_[i];
    for (int k = 0; k < n; ++k)
      if (list[k] == j) {
        list[k] = list[n - 1];
        list[n - 1] = -1;
        --count_[i];
        return;
      }
  }

  // New particle numbers: particle order[k] becomes k, rank[old] = new.
  void renumber(const std::vector<std::int32_t>& order, const std::vector<std::int32_t>& rank) {
    std::vector<std::int32_t> slots(slots_.size(), -1);
    std::vector<Count> count(count_.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::int32_t old = order[k];
      count[k] = count_[old];
      for (int m = 0; m < count_[old]; ++m)
        slots[k * capacity_ + m] = rank[slots_[std::size_t(old) * capacity_ + m]];
    }
    slots_.swap(slots);
    count_.swap(count);
  }

  std::size_t bytes() const {
    return slots_.capacity() * sizeof(std::int32_t) + count_.capacity() * sizeof(Count);
  }

  template <class Writer>
  void save(Writer& w) const {
    w.put_vector(slots_);
    w.put_vector(count_);
    w.put(capacity_);
    w.put(particles_);
  }
  template <class Reader>
  void load(Reader& r, const char* what) {
    slots_ = r.template get_vector<std::int32_t>();
    count_ = r.template get_vector<Count>();
    capacity_ = r.template get<int>();
    particles_ = r.template get<std::int64_t>();
    what_ = what;
    if (slots_.size() != std::size_t(particles_) * std::size_t(capacity_) ||
        count_.size() != std::size_t(particles_))
      throw std::runtime_error("checkpoint: inconsistent engine state");
    move_to_huge_pages(slots_);
  }

 private:
  void grow() {
    // Doubling, up to the largest length `Count` holds.
    const int limit = int(std::numeric_limits<Count>::max());
    if (capacity_ >= limit)
      throw std::runtime_error(std::string("Engine: more than ") + std::to_string(limit) + " " +
                               what_ + " of one particle");
    const int capacity = std::min(capacity_ * 2, limit);
    std::vector<std::int32_t> grown;
    reserve_on_huge_pages(grown, std::size_t(particles_) * capacity);
    grown.assign(std::size_t(particles_) * capacity, -1);
    for (std::int64_t i = 0; i < particles_; ++i)
      std::copy_n(slots_.data() + i * capacity_, count_[i], grown.data() + i * capacity);
    slots_.swap(grown);
    capacity_ = capacity;
  }

  std::vector<std::int32_t> slots_;
  std::vector<Count> count_;
  int capacity_ = 0;
  std::int64_t particles_ = 0;
  const char* what_ = "partners";
};

}  // namespace freecool::particles
