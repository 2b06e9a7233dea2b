// The analysis tests evaluate AD derivatives thousands of times: keep heap pages
// (analysis/heap.hpp explains the measured factor of ten).
#include "analysis/heap.hpp"

namespace {
const bool kHeapRetained = (dsdsa::analysis::retainHeapPages(), true);
}  // namespace
