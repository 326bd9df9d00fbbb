// Subscripts for the allocators' int-indexed loops over std::vector.
#pragma once

#include <cstddef>

namespace garcia::alloc {

using Index = std::size_t;  // a vector subscript
inline Index at(int i) {
  return static_cast<Index>(i);
}  // int loop index -> subscript

}  // namespace garcia::alloc
