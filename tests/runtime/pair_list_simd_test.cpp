// nrt/pair_list_simd.hpp, built for this CPU (-march=native) as generated code is: the eight-wide
// distance test keeps exactly the candidates the scalar test keeps, in 1, 2 and 3-D, for full
// and partial (a cell's last) blocks, and the kept indices are stored in order. The PairList tests
// of pairs_test.cpp also run through it (test_rt_pairs_native).
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "nrt/pair_list_simd.hpp"

namespace {

#ifdef NRT_PAIR_LIST_SIMD
template <int D>
void expect_keep8_is_the_scalar_test(unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<nrt::Vec<D>> r(64);
  for (auto& x : r)
    for (int k = 0; k < D; ++k) x.c[k] = u(gen);
  int checked = 0, kept = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int j = static_cast<int>(gen() % 56);
    const int i = trial % 3 == 0 ? j + static_cast<int>(gen() % 8) : static_cast<int>(gen() % 64);
    const bool self = trial % 2 == 0;
    const int count = trial % 4 == 0 ? 1 + static_cast<int>(gen() % 8) : 8;  // a cell's last block
    // A reach through one of the eight candidates exactly: the boundary case.
    const double reach2 = trial % 5 == 0 ? nrt::list_simd::norm2(r[j + trial % count] - r[i])
                                         : 0.1 + 2.0 * (u(gen) + 1.0);
    const unsigned m = nrt::list_simd::keep8(r.data(), j, r[i], reach2, self, i, count);
    std::vector<int> expect;
    for (int k = 0; k < 8; ++k) {
      const bool keep =
          k < count && nrt::list_simd::norm2(r[j + k] - r[i]) < reach2 && (self || j + k != i);
      EXPECT_EQ((m >> k) & 1u, keep ? 1u : 0u) << "D " << D << " j " << j << " k " << k;
      if (keep) expect.push_back(j + k);
      ++checked;
    }
    std::vector<int> out(9, -1);
    nrt::list_simd::store8(out.data(), m, j);
    out.resize(expect.size());
    EXPECT_EQ(out, expect);
    kept += static_cast<int>(expect.size());
  }
  EXPECT_GT(kept, 0);
  EXPECT_LT(kept, checked);
}
#endif

TEST(PairListSimd, EightWideTestKeepsWhatTheScalarTestKeeps) {
#ifdef NRT_PAIR_LIST_SIMD
  expect_keep8_is_the_scalar_test<1>(1u);
  expect_keep8_is_the_scalar_test<2>(2u);
  expect_keep8_is_the_scalar_test<3>(3u);
#else
  GTEST_SKIP() << "this CPU has no AVX-512: the pair-list build is scalar here";
#endif
}

}  // namespace
