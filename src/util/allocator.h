#pragma once
// Keeps freed memory in the process instead of handing it back to the kernel. Tensor code
// allocates and frees multi-megabyte temporaries at every step; with glibc's defaults each
// one is a fresh mmap whose pages fault in again, and on our (virtualised) machines a page
// fault is slow enough to make an elementwise op 30-100x slower (measured: sigmoid(2x) on
// 1.6M floats, 36 ms before, 1.0 ms after). Call once at program start.

namespace game {

void keep_freed_memory();

}  // namespace game
