// UCT's value table: Q(s,h,.), c(s,h,.) and c(s,h) of Alg. A.2 for every
// visited discretised state-history, shared by every planning thread.
//
// A state-history is packed into a few 64-bit words (KeyPacker), so finding
// it costs one hash of those words and a compare of them. The table is split
// into 256 shards by the hash's high bits. A shard is insert-only: a record
// keeps its index and its address for the table's life, so
//  - finding a record takes no lock: the shard's open-addressing index and
//    the records' keys are published with release stores before anyone can
//    meet them, and a reader that misses a record inserted meanwhile takes
//    the shard's insert lock and looks again;
//  - each record's mutable part (a spin lock, its last UCT-RESET epoch and
//    its 1 + 2|A| values) sits inline in cache-line-aligned storage, so a
//    thread reading or writing a record moves one line (two for |A| > 3)
//    between the cores, not the shard's lock, index and value arrays.
#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

#include "texplore/sdk.hpp"

namespace uct {

// DISCRETIZE(s), the history's length and the history's actions, each in a
// bit field just wide enough for its values (a field never straddles two
// words), so that two state-histories share a packed key exactly when they
// share the planner's discretised key.
class KeyPacker {
 public:
  KeyPacker() = default;
  KeyPacker(const tx::Discretizer& disc, uint32_t num_actions, uint32_t max_history) {
    for (size_t i = 0; i < disc.num_features(); ++i) features_.push_back(place(disc.cells(i) - 1));
    length_ = place(max_history);
    for (uint32_t j = 0; j < max_history; ++j) history_.push_back(place(num_actions - 1));
    words_ = std::max<uint32_t>(1, next_word_ + (next_shift_ > 0 ? 1 : 0));
  }

  uint32_t words() const { return words_; }

  // `out` holds words() words; `h[j]` < num_actions and `hl` <= max_history.
  void pack(const tx::Discretizer& disc, const double* s, const uint32_t* h, uint32_t hl,
            uint64_t* out) const {
    std::fill_n(out, words_, uint64_t{0});
    for (size_t i = 0; i < features_.size(); ++i) put(features_[i], disc.cell(i, s[i]), out);
    put(length_, hl, out);
    for (uint32_t j = 0; j < hl; ++j) put(history_[j], h[j], out);
  }

 private:
  struct Field {
    uint32_t word = 0, shift = 0;
    bool used = false;  // a field of one possible value needs no bits
  };

  Field place(uint64_t largest_value) {
    uint32_t bits = 0;
    while (bits < 64 && (largest_value >> bits) != 0) ++bits;
    Field f;
    if (bits == 0) return f;
    if (next_shift_ + bits > 64) {
      ++next_word_;
      next_shift_ = 0;
    }
    f = {next_word_, next_shift_, true};
    next_shift_ += bits;
    return f;
  }
  static void put(const Field& f, uint64_t v, uint64_t* out) {
    if (f.used) out[f.word] |= v << f.shift;
  }

  std::vector<Field> features_, history_;
  Field length_;
  uint32_t next_word_ = 0, next_shift_ = 0, words_ = 1;
};

inline uint64_t hash_key(const uint64_t* key, uint32_t words) {
  uint64_t h = 0x9E3779B97F4A7C15ull ^ words;
  for (uint32_t i = 0; i < words; ++i) {
    uint64_t x = h ^ key[i];
    h = tx::splitmix64(x);
  }
  return h;
}

// One record's values: [c(s,h), Q(s,h,0..A), c(s,h,0..A)].
struct Layout {
  uint32_t actions = 0;
  uint32_t size() const { return 1 + 2 * actions; }
  static double& visits(double* v) { return v[0]; }
  static double visits(const double* v) { return v[0]; }
  double* q(double* v) const { return v + 1; }
  const double* q(const double* v) const { return v + 1; }
  double* count(double* v) const { return v + 1 + actions; }
  const double* count(const double* v) const { return v + 1 + actions; }
};

// A record's lock. Its critical sections are a few dozen nanoseconds (copy
// or write 1 + 2|A| values), so a waiter spins briefly instead of sleeping in
// the kernel as std::mutex does when it finds the lock taken; after a bounded
// spin it yields, so a holder that was descheduled (RTMBA runs more threads
// than cores) gets its core back.
class SpinLock {
 public:
  void lock() noexcept {
    for (;;) {
      if (!locked_.exchange(true, std::memory_order_acquire)) return;
      for (int spins = 0; locked_.load(std::memory_order_relaxed); ++spins) {
        if (spins < 128) pause();
        else std::this_thread::yield();
      }
    }
  }
  void unlock() noexcept { locked_.store(false, std::memory_order_release); }

 private:
  static void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  std::atomic<bool> locked_{false};
};

// The mutable part of a record, followed in memory by its values.
struct RecordHead {
  SpinLock lock;
  uint32_t epoch = 0;  // the last UCT-RESET applied to the counts (low 32 bits)
};
static_assert(sizeof(RecordHead) == 8, "the values start 8 bytes into a record");

// Fixed-size blocks at stable addresses: block i lives in chunk c, chunk c
// holding kFirst << c blocks, so the array grows without moving a block and
// 32 chunks hold more blocks than a uint32_t index can name. Blocks are
// zeroed and aligned to cache lines; a block's chunk pointer is published
// (release) before the block can be named, so reading needs no lock.
class StableBlocks {
 public:
  static constexpr uint32_t kFirst = 64;
  static constexpr size_t kLine = 64;

  explicit StableBlocks(size_t block_bytes = kLine)
      : stride_((block_bytes + kLine - 1) / kLine * kLine) {}
  StableBlocks(const StableBlocks&) = delete;
  StableBlocks& operator=(const StableBlocks&) = delete;
  ~StableBlocks() {
    for (auto& c : chunks_) std::free(c.load(std::memory_order_relaxed));
  }

  size_t stride() const { return stride_; }

  char* at(uint32_t i) const {
    const uint32_t c = chunk_of(i);
    char* base = chunks_[c].load(std::memory_order_acquire);
    return base + (size_t{i} - first_of(c)) * stride_;
  }
  // Makes block i addressable; the caller serialises calls (the shard's
  // insert lock) and calls it for i = 0, 1, 2, ... in turn.
  char* make(uint32_t i) {
    const uint32_t c = chunk_of(i);
    if (i == first_of(c)) {
      const size_t bytes = (size_t{kFirst} << c) * stride_;
      void* p = std::aligned_alloc(kLine, bytes);
      if (!p) throw std::bad_alloc();
      std::memset(p, 0, bytes);
      chunks_[c].store(static_cast<char*>(p), std::memory_order_release);
    }
    return at(i);
  }

 private:
  // Chunk c starts at block kFirst * (2^c - 1).
  static uint32_t chunk_of(uint32_t i) {
    const uint64_t q = uint64_t{i} / kFirst + 1;
    return 63u - static_cast<uint32_t>(__builtin_clzll(q));
  }
  static uint64_t first_of(uint32_t c) { return uint64_t{kFirst} * ((uint64_t{1} << c) - 1); }

  size_t stride_;
  std::array<std::atomic<char*>, 32> chunks_{};
};

class Shard {
 public:
  Shard(uint32_t key_words, const Layout& layout)
      : words_(key_words),
        keys_(sizeof(uint64_t) * (1 + key_words)),
        records_(sizeof(RecordHead) + sizeof(double) * layout.size()) {}
  Shard(const Shard&) = delete;
  Shard& operator=(const Shard&) = delete;

  // The record holding `key`, or -1; takes no lock.
  int64_t find(const uint64_t* key, uint64_t hash) const {
    const Index* index = index_.load(std::memory_order_acquire);
    return index ? find_in(*index, key, hash) : -1;
  }

  // The record holding `key`, inserted (Q = 0, every count 1, c(s,h) = 0:
  // Alg. A.2 lines 3-4, with UCT-RESET epoch `epoch`) when missing.
  uint32_t find_or_insert(const uint64_t* key, uint64_t hash, const Layout& layout, uint32_t epoch) {
    const int64_t found = find(key, hash);
    if (found >= 0) return static_cast<uint32_t>(found);
    std::lock_guard<std::mutex> guard(insert_mutex_);
    const int64_t again = find(key, hash);  // inserted while we waited
    if (again >= 0) return static_cast<uint32_t>(again);
    const uint32_t r = size_;
    uint64_t* k = reinterpret_cast<uint64_t*>(keys_.make(r));
    k[0] = hash;
    std::copy_n(key, words_, k + 1);
    char* rec = records_.make(r);
    new (rec) RecordHead{};
    head(rec)->epoch = epoch;
    double* v = values(rec);
    std::fill_n(layout.count(v), layout.actions, 1.0);
    ++size_;
    Index* index = index_.load(std::memory_order_relaxed);
    if (!index || size_t{size_} * 2 > index->slots.size()) {
      grow(index);
    } else {
      place(*index, r, hash, std::memory_order_release);
    }
    return r;
  }

  RecordHead* head(uint32_t record) const { return head(records_.at(record)); }
  double* values(uint32_t record) const { return values(records_.at(record)); }

  // Copies another shard's records into this new one; threads may go on
  // planning on `o` (its inserts wait, each record is read under its lock).
  void assign_from(const Shard& o, const Layout& layout) {
    std::lock_guard<std::mutex> guard(o.insert_mutex_);
    for (uint32_t r = 0; r < o.size_; ++r) {
      const uint64_t* k = reinterpret_cast<const uint64_t*>(o.keys_.at(r));
      RecordHead* theirs = o.head(r);
      std::lock_guard<SpinLock> lock(theirs->lock);
      const uint32_t mine = find_or_insert(k + 1, k[0], layout, theirs->epoch);
      std::copy_n(o.values(r), layout.size(), values(mine));
    }
  }

 private:
  struct Index {
    explicit Index(size_t n) : slots(n) {
      for (auto& s : slots) s.store(0, std::memory_order_relaxed);
    }
    std::vector<std::atomic<uint32_t>> slots;  // record + 1; 0 is empty
  };

  static RecordHead* head(char* rec) { return reinterpret_cast<RecordHead*>(rec); }
  static double* values(char* rec) { return reinterpret_cast<double*>(rec + sizeof(RecordHead)); }

  int64_t find_in(const Index& index, const uint64_t* key, uint64_t hash) const {
    const size_t mask = index.slots.size() - 1;
    for (size_t i = hash & mask;; i = (i + 1) & mask) {
      const uint32_t s = index.slots[i].load(std::memory_order_acquire);
      if (s == 0) return -1;
      const uint64_t* k = reinterpret_cast<const uint64_t*>(keys_.at(s - 1));
      if (k[0] == hash && std::equal(key, key + words_, k + 1)) return s - 1;
    }
  }
  void place(Index& index, uint32_t r, uint64_t hash, std::memory_order order) {
    const size_t mask = index.slots.size() - 1;
    size_t i = hash & mask;
    while (index.slots[i].load(std::memory_order_relaxed) != 0) i = (i + 1) & mask;
    index.slots[i].store(r + 1, order);
  }
  // A new index twice the size, published whole; the old one stays readable
  // (readers may still be in it) until the shard goes.
  void grow(Index* old) {
    auto bigger = std::make_unique<Index>(std::max<size_t>(16, old ? old->slots.size() * 2 : 16));
    for (uint32_t r = 0; r < size_; ++r)
      place(*bigger, r, reinterpret_cast<const uint64_t*>(keys_.at(r))[0], std::memory_order_relaxed);
    index_.store(bigger.get(), std::memory_order_release);
    indexes_.push_back(std::move(bigger));
  }

  uint32_t words_;
  StableBlocks keys_;     // per record: hash, key words (written once)
  StableBlocks records_;  // per record: RecordHead, values
  mutable std::mutex insert_mutex_;
  uint32_t size_ = 0;  // under insert_mutex_
  std::atomic<Index*> index_{nullptr};
  std::vector<std::unique_ptr<Index>> indexes_;  // every index made, the last is current
};

class ValueTable {
 public:
  static constexpr uint32_t kShards = 256;

  ValueTable() = default;
  ValueTable(uint32_t key_words, const Layout& layout) : layout_(layout) {
    for (auto& s : shards_) s = std::make_unique<Shard>(key_words, layout);
  }
  // A copy of `o`, which threads may go on planning on.
  ValueTable(const ValueTable& o, uint32_t key_words) : ValueTable(key_words, o.layout_) {
    for (uint32_t i = 0; i < kShards; ++i) shards_[i]->assign_from(*o.shards_[i], layout_);
  }
  ValueTable& operator=(ValueTable&&) = default;

  // The high bits pick the shard, the low ones the slot inside it.
  static uint32_t shard_of(uint64_t hash) { return static_cast<uint32_t>(hash >> 56); }
  Shard& shard(uint32_t i) { return *shards_[i]; }
  const Shard& shard(uint32_t i) const { return *shards_[i]; }

 private:
  Layout layout_;
  std::array<std::unique_ptr<Shard>, kShards> shards_;
};

}  // namespace uct
