// SPDX-License-Identifier: Apache-2.0
// ZBT SRAM contents with lazy page allocation (see zbt_storage.h).
#include "gfx/zbt/zbt_storage.h"

#include <algorithm>
#include <stdexcept>

namespace gfx::zbt {

ZbtStorage::ZbtStorage(std::size_t words, std::size_t page_words) : words_(words) {
  if (words == 0) throw std::invalid_argument("ZBT storage needs at least one word");
  if (page_words == 0 || (page_words & (page_words - 1)) != 0) {
    throw std::invalid_argument("ZBT page size must be a power of two");
  }
  page_shift_ = 0;
  while ((std::size_t{1} << page_shift_) < page_words) ++page_shift_;
  pages_.resize((words + page_words - 1) >> page_shift_);
}

std::uint64_t* ZbtStorage::allocate_page(std::uint64_t addr) {
  auto& page = pages_[addr >> page_shift_];
  page = std::make_unique<std::uint64_t[]>(page_words());  // value-initialised: zeros
  ++pages_allocated_;
  return page.get();
}

const std::uint64_t* ZbtStorage::page_for_read(std::uint64_t addr) const {
  return pages_[addr >> page_shift_].get();
}

bool ZbtStorage::write_word(std::uint64_t addr, std::uint64_t data, unsigned lane_mask) {
  if (!contains(addr)) {
    ++out_of_range_writes_;
    return false;
  }
  const std::uint64_t bits = lane_bits(lane_mask & kAllLanes);
  if (bits == 0) return true;
  std::uint64_t& word = page_for_write(addr)[addr & (page_words() - 1)];
  word = (word & ~bits) | (data & bits);
  return true;
}

std::uint64_t ZbtStorage::read_word(std::uint64_t addr) const {
  if (!contains(addr)) {
    ++out_of_range_reads_;
    return 0;
  }
  const std::uint64_t* page = page_for_read(addr);
  return page ? page[addr & (page_words() - 1)] : 0;
}

std::size_t ZbtStorage::write_words(std::uint64_t addr, const std::uint64_t* data, std::size_t n,
                                    unsigned lane_mask) {
  std::size_t inside = 0;
  for (std::size_t k = 0; k < n; ++k) {
    // contains(addr, k + 1) rather than contains(addr + k): no wrap-around.
    if (contains(addr, std::uint64_t{k} + 1)) {
      inside += write_word(addr + k, data[k], lane_mask) ? 1 : 0;
    } else {
      ++out_of_range_writes_;
    }
  }
  return inside;
}

std::size_t ZbtStorage::read_words(std::uint64_t addr, std::uint64_t* out, std::size_t n) const {
  std::size_t inside = 0;
  std::size_t k = 0;
  while (k < n) {
    const std::uint64_t a = addr + k;
    if (!contains(addr, std::uint64_t{k} + 1)) {
      out[k++] = 0;
      ++out_of_range_reads_;
      continue;
    }
    // Copy to the end of this page (or of the request) in one go.
    const std::uint64_t offset = a & (page_words() - 1);
    const std::size_t run = static_cast<std::size_t>(
        std::min<std::uint64_t>({n - k, page_words() - offset, words_ - a}));
    const std::uint64_t* page = page_for_read(a);
    if (page) {
      std::copy(page + offset, page + offset + run, out + k);
    } else {
      std::fill(out + k, out + k + run, std::uint64_t{0});
    }
    k += run;
    inside += run;
  }
  return inside;
}

std::size_t ZbtStorage::fill(std::uint64_t addr, std::size_t n, std::uint64_t word) {
  word &= kWordMask;
  std::size_t inside = 0;
  std::size_t k = 0;
  while (k < n) {
    const std::uint64_t a = addr + k;
    if (!contains(addr, std::uint64_t{k} + 1)) {
      // Everything from here on is outside too.
      out_of_range_writes_ += n - k;
      break;
    }
    const std::uint64_t offset = a & (page_words() - 1);
    const std::size_t run = static_cast<std::size_t>(
        std::min<std::uint64_t>({n - k, page_words() - offset, words_ - a}));
    std::uint64_t* page = page_for_write(a);
    std::fill(page + offset, page + offset + run, word);
    k += run;
    inside += run;
  }
  return inside;
}

std::size_t ZbtStorage::write_pixels(const PixelWrite* px, std::size_t n) {
  // A line's pixels mostly share a page: look it up once per page change
  // rather than per pixel.
  std::size_t inside = 0;
  std::uint64_t* page = nullptr;
  std::uint64_t page_index = ~std::uint64_t{0};
  const std::uint64_t offset_mask = page_words() - 1;
  for (std::size_t k = 0; k < n; ++k) {
    const ZbtWrite w = to_word_write(px[k]);
    if (!contains(w.addr)) {
      ++out_of_range_writes_;
      continue;
    }
    if ((w.addr >> page_shift_) != page_index) {
      page_index = w.addr >> page_shift_;
      page = page_for_write(w.addr);
    }
    const std::uint64_t bits = (w.lanes == kLanesHigh) ? lane_bits(kLanesHigh) : lane_bits(kLanesLow);
    std::uint64_t& word = page[w.addr & offset_mask];
    word = (word & ~bits) | (w.data & bits);
    ++inside;
  }
  return inside;
}

void ZbtStorage::release() {
  for (auto& page : pages_) page.reset();
  pages_allocated_ = 0;
}

}  // namespace gfx::zbt
