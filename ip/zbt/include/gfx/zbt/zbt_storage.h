// SPDX-License-Identifier: Apache-2.0
// ZBT SRAM contents: 36-bit words (256 K by default, `ip.zbt.words`) with
// byte-lane write enables. Storage is allocated lazily, one page at a time,
// when a page is first written; reads of untouched pages return 0.
//
// Out-of-range accesses never touch memory: a write outside [0, words) is
// dropped and counted, a read outside returns 0 and is counted. The storage
// does not throw on them; the port in front of it (the register bank's ZBT
// window, say) decides what error its bus reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "gfx/zbt/zbt_word.h"

namespace gfx::zbt {

class ZbtStorage {
 public:
  static constexpr std::size_t kDefaultWords = 256 * 1024;  // zbt_addr is 18 bits
  static constexpr std::size_t kDefaultPageWords = 4096;

  // page_words must be a power of two (std::invalid_argument otherwise);
  // words must be > 0.
  explicit ZbtStorage(std::size_t words = kDefaultWords,
                      std::size_t page_words = kDefaultPageWords);

  std::size_t words() const { return words_; }
  std::size_t page_words() const { return std::size_t{1} << page_shift_; }
  bool contains(std::uint64_t addr, std::uint64_t n = 1) const {
    return addr < words_ && n <= words_ - addr;
  }

  // Writes the lanes of lane_mask (bit k = lane k, bits 9k+8..9k) of data;
  // bits of data above 35 are ignored. Returns false (and counts) when addr
  // is out of range. A mask of 0 writes nothing and allocates nothing.
  bool write_word(std::uint64_t addr, std::uint64_t data, unsigned lane_mask = kAllLanes);
  // 0 for untouched pages; 0 and counted when out of range.
  std::uint64_t read_word(std::uint64_t addr) const;

  // Block forms; words outside the range are dropped / read as 0 and
  // counted. Return the number of words inside the range.
  std::size_t write_words(std::uint64_t addr, const std::uint64_t* data, std::size_t n,
                          unsigned lane_mask = kAllLanes);
  std::size_t read_words(std::uint64_t addr, std::uint64_t* out, std::size_t n) const;
  std::size_t fill(std::uint64_t addr, std::size_t n, std::uint64_t word);
  // Pixel writes (to_word_write's word, lanes and data for each), as
  // write_word would do them one by one.
  std::size_t write_pixels(const PixelWrite* px, std::size_t n);

  std::size_t pages_allocated() const { return pages_allocated_; }
  std::size_t bytes_allocated() const { return pages_allocated_ * page_words() * sizeof(std::uint64_t); }
  std::uint64_t out_of_range_writes() const { return out_of_range_writes_; }
  std::uint64_t out_of_range_reads() const { return out_of_range_reads_; }

  // Frees every page (contents become 0); counters are kept.
  void release();

 private:
  // The page of addr, allocated (zeros) on its first write.
  std::uint64_t* page_for_write(std::uint64_t addr) {
    std::uint64_t* page = pages_[addr >> page_shift_].get();
    return page ? page : allocate_page(addr);
  }
  std::uint64_t* allocate_page(std::uint64_t addr);
  const std::uint64_t* page_for_read(std::uint64_t addr) const;

  std::size_t words_;
  unsigned page_shift_;
  std::vector<std::unique_ptr<std::uint64_t[]>> pages_;
  std::size_t pages_allocated_ = 0;
  std::uint64_t out_of_range_writes_ = 0;
  mutable std::uint64_t out_of_range_reads_ = 0;
};

}  // namespace gfx::zbt
