// The event queue over particles, keyed by each particle's one event time: a calendar queue
// (Paul, J. Comput. Phys. 221, 615 (2007); as in Smallenburg's EDMD). Buckets of a fixed width
// hold unsorted lists; the current bucket is a small 4-ary heap; events beyond one "year" of
// buckets wait in an overflow list. O(1) per event, cache-friendly at large N.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "particles/huge_pages.hpp"
#include "particles/pair_events.hpp"

namespace freecool::particles {

// A particle's place in the queue: its bucket-list links and slot (bucket, or slot_heap,
// slot_overflow, slot_deferred); in the heap `next` is its place in the heap, deferred its
// place in the log of deferred insertions (it is in no list then). The host keeps these in the
// record every event of the particle reads anyway.
struct QueueLinks {
  std::int32_t next, previous, slot;
};
inline constexpr std::int32_t slot_heap = -1, slot_overflow = -2, slot_deferred = -3;

// Buckets ahead of the current one whose lists a host may read ahead of time (prefetching):
// deferred insertions are linked in before the queue comes this close to them.
inline constexpr std::int64_t queue_lookahead = 8;

// Host: QueueLinks& links(std::int32_t), const QueueLinks& links(std::int32_t) const,
// double event_time(std::int32_t) const (`never`: no event), and
// void entering_heap(std::int32_t) (a hint: this particle's event is among the next ones).
// Every operation takes the host, so that it inlines into the host's event loop.
template <class Host>
class CalendarQueue {
 public:
  struct HeapEntry {
    double time;
    std::int32_t particle;
  };
  // A deferred insertion (slot_deferred, links.next = its place in the log).
  struct PendingInsert {
    std::int64_t bucket;
    std::int32_t particle;
    std::int32_t padding;  // zero: the checkpoint's bytes are all defined
  };
  // Insertions more than this many buckets ahead are deferred (with `defer`), into a log of
  // pending_capacity entries.
  static constexpr std::int64_t defer_distance = 16;
  static constexpr std::size_t pending_capacity = 128;
  static_assert(defer_distance > queue_lookahead);

  // Every particle 0 .. count - 1 in the queue, the clock at `now`. Large N: `defer`
  // insertions far ahead (see flush_pending).
  void build(Host& host, std::int32_t count, double now, bool defer);

  bool empty() const { return heap_.empty(); }
  std::int32_t top() const { return heap_[0].particle; }
  double top_time() const { return heap_.empty() ? never : heap_[0].time; }
  const std::vector<HeapEntry>& heap() const { return heap_; }
  static constexpr std::size_t heap_arity = 4;  // half the depth of a binary heap, four
                                                // children in one cache line

  // After particle i's event time changed (it is in the queue).
  void update(Host& host, std::int32_t i);

  // For readers ahead of the queue: the current bucket, and the head of bucket b's list.
  std::int64_t base_bucket() const { return base_bucket_; }
  std::int32_t slot_of(std::int64_t bucket) const { return std::int32_t(bucket & bucket_mask_); }
  const std::int32_t& head(std::int64_t bucket) const { return bucket_head_[bucket & bucket_mask_]; }

  // Broken links or misplaced particles (the invariant checker).
  std::int64_t inconsistencies(const Host& host, std::int32_t count) const;
  std::size_t bytes() const {
    return heap_.capacity() * sizeof(HeapEntry) + bucket_head_.capacity() * sizeof(std::int32_t) +
           pending_.capacity() * sizeof(PendingInsert);
  }

  // The checkpointed state, in the order of the engine's checkpoint table; then the derived.
  // (Self: the queue, const when saving.)
  template <class Self, class Io>
  static void fields(Self& q, Io& io) {
    io.vector(q.heap_);
    io.vector(q.bucket_head_);
    io.value(q.overflow_head_);
    io.vector(q.pending_);
    io.value(q.base_bucket_);
    io.value(q.bucket_mask_);
    io.value(q.bucket_width_);
    io.value(q.inverse_bucket_width_);
  }
  void after_load(bool defer) {
    defer_ = defer;
    pending_.reserve(pending_capacity);
    pending_first_bucket_ = std::numeric_limits<std::int64_t>::max();
    for (const PendingInsert& e : pending_)
      pending_first_bucket_ = std::min(pending_first_bucket_, e.bucket);
    move_to_huge_pages(bucket_head_);
  }

 private:
  std::int64_t bucket_of(double time) const;
  void insert(Host& host, std::int32_t i);  // into the bucket of its event time
  void insert(Host& host, std::int32_t i, double time, std::int64_t bucket);
  void remove(Host& host, std::int32_t i);
  void refill(Host& host);
  void redistribute_overflow(Host& host);
  bool buckets_hold_particles() const {
    return std::any_of(bucket_head_.begin(), bucket_head_.end(),
                       [](std::int32_t head) { return head >= 0; });
  }
  void list_push(Host& host, std::int32_t& head, std::int32_t i, std::int32_t slot);
  void list_remove(Host& host, std::int32_t& head, std::int32_t i);
  void flush_pending(Host& host);
  void heap_push(Host& host, std::int32_t i, double time);
  void heap_remove(Host& host, std::int32_t i);
  void heap_sift_up(Host& host, std::size_t k);
  void heap_sift_down(Host& host, std::size_t k);

  std::vector<HeapEntry> heap_;           // the current bucket, as a heap
  std::vector<std::int32_t> bucket_head_;  // first particle of each bucket's list
  std::int32_t overflow_head_ = -1;
  // Large N: insertions into buckets far ahead wait in this log and are linked in batches, so
  // that the cache misses on their bucket heads overlap instead of each stalling its event.
  std::vector<PendingInsert> pending_;
  // The earliest bucket in pending_ (voided entries included; derived, kept up to date).
  std::int64_t pending_first_bucket_ = std::numeric_limits<std::int64_t>::max();
  bool defer_ = false;
  QueueLinks spare_links_{};  // where list_push's back link goes when the list was empty
  std::int64_t base_bucket_ = 0;  // absolute index of the current bucket
  std::int64_t bucket_mask_ = 0;  // bucket count - 1 (a power of two)
  double bucket_width_ = 1.0, inverse_bucket_width_ = 1.0;
};

template <class Host>
std::int64_t CalendarQueue<Host>::bucket_of(double time) const {
  const double b = std::floor(time * inverse_bucket_width_);
  if (!(b < 4e18)) return std::numeric_limits<std::int64_t>::max();  // never (or far away)
  return std::int64_t(b);
}

template <class Host>
void CalendarQueue<Host>::list_push(Host& host, std::int32_t& head, std::int32_t i,
                                           std::int32_t slot) {
  QueueLinks& own = host.links(i);
  own.previous = -1;
  own.next = head;
  // The old head (if any) points back to i; for an empty list the store goes to a spare link
  // instead. The address is chosen by integer masks, not a branch (whether the bucket is empty
  // is unpredictable), and nothing is loaded (the old head's line may be far).
  const auto empty = std::uintptr_t(std::intptr_t(head >> 31));  // all ones if empty, else 0
  const auto old_head = reinterpret_cast<std::uintptr_t>(&host.links(head & ~std::int32_t(empty)));
  const auto spare = reinterpret_cast<std::uintptr_t>(&spare_links_);
  reinterpret_cast<QueueLinks*>((old_head & ~empty) | (spare & empty))->previous = i;
  head = i;
  own.slot = slot;
}

template <class Host>
void CalendarQueue<Host>::list_remove(Host& host, std::int32_t& head, std::int32_t i) {
  const std::int32_t previous = host.links(i).previous, next = host.links(i).next;
  if (previous >= 0)
    host.links(previous).next = next;
  else
    head = next;
  if (next >= 0) host.links(next).previous = previous;
}

template <class Host>
void CalendarQueue<Host>::heap_push(Host& host, std::int32_t i, double time) {
  heap_.push_back({time, i});
  host.links(i).slot = slot_heap;
  heap_sift_up(host, heap_.size() - 1);
}

template <class Host>
void CalendarQueue<Host>::heap_remove(Host& host, std::int32_t i) {
  const std::size_t k = std::size_t(host.links(i).next);  // its place in the heap
  const HeapEntry last = heap_.back();
  heap_.pop_back();
  if (k >= heap_.size()) return;
  const double old = heap_[k].time;
  heap_[k] = last;
  host.links(last.particle).next = std::int32_t(k);
  if (last.time < old)
    heap_sift_up(host, k);
  else
    heap_sift_down(host, k);
}

template <class Host>
void CalendarQueue<Host>::heap_sift_up(Host& host, std::size_t k) {
  const HeapEntry entry = heap_[k];
  while (k > 0) {
    const std::size_t parent = (k - 1) / heap_arity;
    if (!(entry.time < heap_[parent].time)) break;
    heap_[k] = heap_[parent];
    host.links(heap_[k].particle).next = std::int32_t(k);
    k = parent;
  }
  heap_[k] = entry;
  host.links(entry.particle).next = std::int32_t(k);
}

template <class Host>
void CalendarQueue<Host>::heap_sift_down(Host& host, std::size_t k) {
  const HeapEntry entry = heap_[k];
  const std::size_t n = heap_.size();
  while (true) {
    const std::size_t first = heap_arity * k + 1;
    if (first >= n) break;
    std::size_t child;
    if (first + heap_arity <= n) {
      // Branch-free minimum of four (the comparisons are unpredictable).
      const HeapEntry* c = heap_.data() + first;
      const std::size_t a = first + (c[1].time < c[0].time);
      const std::size_t b = first + 2 + (c[3].time < c[2].time);
      child = heap_[b].time < heap_[a].time ? b : a;
    } else {
      child = first;
      for (std::size_t c = first + 1; c < n; ++c)
        if (heap_[c].time < heap_[child].time) child = c;
    }
    if (!(heap_[child].time < entry.time)) break;
    heap_[k] = heap_[child];
    host.links(heap_[k].particle).next = std::int32_t(k);
    k = child;
  }
  heap_[k] = entry;
  host.links(entry.particle).next = std::int32_t(k);
}

template <class Host>
void CalendarQueue<Host>::insert(Host& host, std::int32_t i) {
  const double time = host.event_time(i);
  insert(host, i, time, bucket_of(time));
}

template <class Host>
void CalendarQueue<Host>::insert(Host& host, std::int32_t i, double time, std::int64_t b) {
  if (b <= base_bucket_)
    heap_push(host, i, time);
  else if (b - base_bucket_ > bucket_mask_)
    list_push(host, overflow_head_, i, slot_overflow);
  else if (!defer_ || b - base_bucket_ <= defer_distance)
    list_push(host, bucket_head_[b & bucket_mask_], i, std::int32_t(b & bucket_mask_));
  else {
    host.links(i).slot = slot_deferred;
    host.links(i).next = std::int32_t(pending_.size());
    pending_.push_back({b, i, 0});
    pending_first_bucket_ = std::min(pending_first_bucket_, b);
    if (pending_.size() == pending_capacity) flush_pending(host);
  }
}

template <class Host>
void CalendarQueue<Host>::flush_pending(Host& host) {
  // Software-pipelined: the bucket head of entry k + far and the node of the head of entry
  // k + near are requested while entry k is linked.
  constexpr std::size_t far = 16, near = 8;
  const PendingInsert* e = pending_.data();
  const std::size_t n = pending_.size();
  auto head = [&](std::size_t k) -> std::int32_t& {
    return bucket_head_[e[k].bucket & bucket_mask_];
  };
  auto request_head_node = [&](std::size_t k) {
    const std::int32_t h = head(k);
    if (h >= 0) __builtin_prefetch(&host.links(h), 1);
  };
  for (std::size_t k = 0; k < std::min(n, far); ++k) __builtin_prefetch(&head(k), 1);
  for (std::size_t k = 0; k < std::min(n, near); ++k) request_head_node(k);
  for (std::size_t k = 0; k < n; ++k) {
    if (k + far < n) __builtin_prefetch(&head(k + far), 1);
    if (k + near < n) request_head_node(k + near);
    const std::int32_t i = e[k].particle;
    // Entries whose particle has been removed or re-queued since are void.
    if (host.links(i).slot != slot_deferred || host.links(i).next != std::int32_t(k)) continue;
    list_push(host, head(k), i, std::int32_t(e[k].bucket & bucket_mask_));
  }
  pending_.clear();
  pending_first_bucket_ = std::numeric_limits<std::int64_t>::max();
}

template <class Host>
void CalendarQueue<Host>::remove(Host& host, std::int32_t i) {
  const std::int32_t slot = host.links(i).slot;
  if (slot == slot_heap)
    heap_remove(host, i);
  else if (slot == slot_deferred)
    host.links(i).next = -1;  // its log entry is void
  else if (slot == slot_overflow)
    list_remove(host, overflow_head_, i);
  else
    list_remove(host, bucket_head_[slot], i);
}

template <class Host>
void CalendarQueue<Host>::update(Host& host, std::int32_t i) {
  const double time = host.event_time(i);
  const std::int64_t b = bucket_of(time);
  if (host.links(i).slot == slot_heap && b <= base_bucket_) {
    const std::size_t k = std::size_t(host.links(i).next);
    const double old = heap_[k].time;
    heap_[k].time = time;
    if (time < old)
      heap_sift_up(host, k);
    else
      heap_sift_down(host, k);
  } else {
    remove(host, i);
    insert(host, i, time, b);
  }
  if (heap_.empty()) refill(host);
}

template <class Host>
void CalendarQueue<Host>::redistribute_overflow(Host& host) {
  std::int32_t j = overflow_head_;
  while (j >= 0) {
    const std::int32_t next = host.links(j).next;
    if (bucket_of(host.event_time(j)) - base_bucket_ <= bucket_mask_) {
      list_remove(host, overflow_head_, j);
      insert(host, j);
    }
    j = next;
  }
}

template <class Host>
void CalendarQueue<Host>::refill(Host& host) {
  std::int64_t empty_buckets = 0;
  while (heap_.empty()) {
    if (empty_buckets > bucket_mask_) {
      // A whole year of empty buckets: jump to the earliest waiting event, unless the flush or
      // the redistribution at the year's start has linked particles into buckets ahead (within
      // the year: stepping on reaches them).
      flush_pending(host);
      if (buckets_hold_particles()) {
        empty_buckets = 0;
        continue;
      }
      std::int64_t earliest = std::numeric_limits<std::int64_t>::max();
      for (std::int32_t j = overflow_head_; j >= 0; j = host.links(j).next)
        earliest = std::min(earliest, bucket_of(host.event_time(j)));
      if (earliest == std::numeric_limits<std::int64_t>::max()) return;  // nothing will happen
      base_bucket_ = earliest;
      redistribute_overflow(host);
      empty_buckets = 0;
      continue;
    }
    ++base_bucket_;
    ++empty_buckets;
    if (base_bucket_ + queue_lookahead >= pending_first_bucket_) flush_pending(host);
    if ((base_bucket_ & bucket_mask_) == 0) redistribute_overflow(host);
    std::int32_t& head = bucket_head_[base_bucket_ & bucket_mask_];
    for (std::int32_t j = head; j >= 0;) {
      host.entering_heap(j);
      const std::int32_t next = host.links(j).next;
      heap_push(host, j, host.event_time(j));
      j = next;
    }
    head = -1;
  }
}

template <class Host>
void CalendarQueue<Host>::build(Host& host, std::int32_t count, double now, bool defer) {
  // Bucket width: three times the mean delay of the predicted events over N, so that about
  // three events fall in each bucket near the front (fewer empty buckets to step over, a heap
  // still tiny); 2N buckets span about six mean delays.
  defer_ = defer;
  double delay_sum = 0.0;
  std::int64_t finite = 0;
  for (std::int32_t i = 0; i < count; ++i) {
    const double t = host.event_time(i);
    if (t < never) {
      delay_sum += t - now;
      ++finite;
    }
  }
  const double mean_delay = finite > 0 ? delay_sum / double(finite) : 0.0;
  bucket_width_ = mean_delay > 0.0 ? 3.0 * mean_delay / double(finite) : 1.0;
  inverse_bucket_width_ = 1.0 / bucket_width_;
  std::int64_t buckets = 16;
  while (buckets < 2 * std::int64_t(count)) buckets *= 2;
  bucket_mask_ = buckets - 1;
  reserve_on_huge_pages(bucket_head_, std::size_t(buckets));
  bucket_head_.assign(std::size_t(buckets), -1);
  for (std::int32_t i = 0; i < count; ++i) host.links(i) = {-1, -1, slot_overflow};
  heap_.clear();
  heap_.reserve(64);
  overflow_head_ = -1;
  pending_.clear();
  pending_.reserve(pending_capacity);
  pending_first_bucket_ = std::numeric_limits<std::int64_t>::max();
  base_bucket_ = bucket_of(now);
  for (std::int32_t i = 0; i < count; ++i) insert(host, i);
  refill(host);
}

template <class Host>
std::int64_t CalendarQueue<Host>::inconsistencies(const Host& host, std::int32_t count) const {
  // Each heap entry carries its particle's event time and knows its place, and a particle in a
  // bucket's list is in the bucket of its event time, ahead of the current one and within a
  // year (refill moves a bucket into the heap on that promise).
  std::int64_t wrong = 0;
  for (std::size_t k = 0; k < heap_.size(); ++k) {
    const std::int32_t j = heap_[k].particle;
    if (j < 0 || j >= count || host.links(j).slot != slot_heap ||
        host.links(j).next != std::int32_t(k) || !(heap_[k].time == host.event_time(j)))
      ++wrong;
  }
  for (std::int32_t i = 0; i < count; ++i) {
    const std::int32_t slot = host.links(i).slot;
    if (slot < 0) continue;  // heap, overflow, log
    const std::int64_t b = bucket_of(host.event_time(i));
    if (b <= base_bucket_ || b - base_bucket_ > bucket_mask_ || (b & bucket_mask_) != slot)
      ++wrong;
  }
  return wrong;
}

}  // namespace freecool::particles
