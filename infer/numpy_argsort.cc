// SPDX-License-Identifier: MIT
// Written from the algorithm numpy documents for its quicksort kind (median-of-three
// quicksort, insertion sort for partitions of at most 16, heapsort when the recursion
// depth passes 2 log2 n), step for step, so that equal values end in the same order.
#include "infer/numpy_argsort.h"

#include <cmath>
#include <numeric>
#include <tuple>
#include <utility>

namespace graspkit::infer {
namespace {

constexpr int kSmallQuicksort = 15;

// numpy's DOUBLE_LT: NaNs sort last.
bool Less(double a, double b) { return a < b || (b != b && a == a); }

int MostSignificantBit(size_t n) {
  int depth = 0;
  while (n >>= 1) ++depth;
  return depth;
}

void HeapSort(const double* v, int* tosort, long n) {
  int* a = tosort - 1;  // heap indexing from 1
  for (long l = n >> 1; l > 0; --l) {
    const int tmp = a[l];
    long i = l, j = l << 1;
    while (j <= n) {
      if (j < n && Less(v[a[j]], v[a[j + 1]])) j += 1;
      if (!Less(v[tmp], v[a[j]])) break;
      a[i] = a[j];
      i = j;
      j += j;
    }
    a[i] = tmp;
  }
  for (; n > 1;) {
    const int tmp = a[n];
    a[n] = a[1];
    n -= 1;
    long i = 1, j = 2;
    while (j <= n) {
      if (j < n && Less(v[a[j]], v[a[j + 1]])) j++;
      if (!Less(v[tmp], v[a[j]])) break;
      a[i] = a[j];
      i = j;
      j += j;
    }
    a[i] = tmp;
  }
}

}  // namespace

std::vector<int> NumpyArgsort(const std::vector<double>& values) {
  std::vector<int> order(values.size());
  std::iota(order.begin(), order.end(), 0);
  if (values.size() < 2) return order;
  const double* v = values.data();
  int* pl = order.data();
  int* pr = order.data() + order.size() - 1;
  std::vector<std::pair<int*, int*>> stack;
  std::vector<int> depths;
  int depth = MostSignificantBit(values.size()) * 2;
  for (;;) {
    if (depth < 0) {
      HeapSort(v, pl, pr - pl + 1);
    } else {
      while (pr - pl > kSmallQuicksort) {
        int* pm = pl + ((pr - pl) >> 1);
        if (Less(v[*pm], v[*pl])) std::swap(*pm, *pl);
        if (Less(v[*pr], v[*pm])) std::swap(*pr, *pm);
        if (Less(v[*pm], v[*pl])) std::swap(*pm, *pl);
        const double vp = v[*pm];
        int* pi = pl;
        int* pj = pr - 1;
        std::swap(*pm, *pj);
        for (;;) {
          do ++pi;
          while (Less(v[*pi], vp));
          do --pj;
          while (Less(vp, v[*pj]));
          if (pi >= pj) break;
          std::swap(*pi, *pj);
        }
        std::swap(*pi, *(pr - 1));
        // The larger part waits on the stack.
        if (pi - pl < pr - pi) {
          stack.emplace_back(pi + 1, pr);
          pr = pi - 1;
        } else {
          stack.emplace_back(pl, pi - 1);
          pl = pi + 1;
        }
        depths.push_back(--depth);
      }
      for (int* pi = pl + 1; pi <= pr; ++pi) {
        const int vi = *pi;
        const double vp = v[vi];
        int* pj = pi;
        int* pk = pi - 1;
        while (pj > pl && Less(vp, v[*pk])) *pj-- = *pk--;
        *pj = vi;
      }
    }
    if (stack.empty()) break;
    std::tie(pl, pr) = stack.back();
    stack.pop_back();
    depth = depths.back();
    depths.pop_back();
  }
  return order;
}

}  // namespace graspkit::infer
