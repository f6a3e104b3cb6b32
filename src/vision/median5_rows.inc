// One instance of the 5x5 median's row loop (included by median5.cc once per instruction set, with
// KITTWIN_M5_NAME, _TARGET, _VEC, _LANES, _LOAD, _STORE, MN and MX defined).
// Rows [y0, y1) of dst. `sorted` is scratch for 5 rank rows of W + 4 + 2 * LANES values: rank row
// r holds at x + 2 the r-th smallest of column x over rows y-2..y+2 (clamped: BORDER_REPLICATE),
// and at its ends the replicated columns -2, -1, W, W+1.
__attribute__((target(KITTWIN_M5_TARGET))) void KITTWIN_M5_NAME(const cv::Mat1w& src,
                                                                 cv::Mat1w& dst, int y0, int y1,
                                                                 uint16_t* sorted) {
  using V = KITTWIN_M5_VEC;
  constexpr int L = KITTWIN_M5_LANES;
  const int W = src.cols, H = src.rows, stride = W + 4 + 2 * L;
  uint16_t* rank[5];
  for (int r = 0; r < 5; ++r) rank[r] = sorted + r * stride;
  alignas(64) uint16_t tail[L];
  for (int y = y0; y < y1; ++y) {
    const uint16_t* in[5];
    for (int k = 0; k < 5; ++k) in[k] = src.ptr<uint16_t>(std::clamp(y + k - 2, 0, H - 1));
    int x = 0;
    for (; x + L <= W; x += L) {
      V c[5];
      for (int k = 0; k < 5; ++k) c[k] = KITTWIN_M5_LOAD(in[k] + x);
      // The optimal 9-comparator sort of 5.
      constexpr int kSort5[9][2] = {{0, 1}, {3, 4}, {2, 4}, {2, 3}, {0, 3},
                                    {0, 2}, {1, 4}, {1, 3}, {1, 2}};
      for (const auto& ab : kSort5) {
        const V lo = MN(c[ab[0]], c[ab[1]]);
        c[ab[1]] = MX(c[ab[0]], c[ab[1]]);
        c[ab[0]] = lo;
      }
      for (int r = 0; r < 5; ++r) KITTWIN_M5_STORE(rank[r] + x + 2, c[r]);
    }
    for (; x < W; ++x) {
      uint16_t c[5] = {in[0][x], in[1][x], in[2][x], in[3][x], in[4][x]};
      std::sort(c, c + 5);
      for (int r = 0; r < 5; ++r) rank[r][x + 2] = c[r];
    }
    for (int r = 0; r < 5; ++r) {
      rank[r][0] = rank[r][1] = rank[r][2];
      rank[r][W + 2] = rank[r][W + 3] = rank[r][W + 1];
    }
    uint16_t* out = dst.ptr<uint16_t>(y);
    for (x = 0; x < W; x += L) {
      // Column C of the window at x is column x - 2 + C, at rank-row index x + C.
      const V s0_0 = KITTWIN_M5_LOAD(rank[0] + x), s0_1 = KITTWIN_M5_LOAD(rank[0] + x + 1),
              s0_2 = KITTWIN_M5_LOAD(rank[0] + x + 2), s0_3 = KITTWIN_M5_LOAD(rank[0] + x + 3),
              s0_4 = KITTWIN_M5_LOAD(rank[0] + x + 4);
      const V s1_0 = KITTWIN_M5_LOAD(rank[1] + x), s1_1 = KITTWIN_M5_LOAD(rank[1] + x + 1),
              s1_2 = KITTWIN_M5_LOAD(rank[1] + x + 2), s1_3 = KITTWIN_M5_LOAD(rank[1] + x + 3),
              s1_4 = KITTWIN_M5_LOAD(rank[1] + x + 4);
      const V s2_0 = KITTWIN_M5_LOAD(rank[2] + x), s2_1 = KITTWIN_M5_LOAD(rank[2] + x + 1),
              s2_2 = KITTWIN_M5_LOAD(rank[2] + x + 2), s2_3 = KITTWIN_M5_LOAD(rank[2] + x + 3),
              s2_4 = KITTWIN_M5_LOAD(rank[2] + x + 4);
      const V s3_0 = KITTWIN_M5_LOAD(rank[3] + x), s3_1 = KITTWIN_M5_LOAD(rank[3] + x + 1),
              s3_2 = KITTWIN_M5_LOAD(rank[3] + x + 2), s3_3 = KITTWIN_M5_LOAD(rank[3] + x + 3),
              s3_4 = KITTWIN_M5_LOAD(rank[3] + x + 4);
      const V s4_0 = KITTWIN_M5_LOAD(rank[4] + x), s4_1 = KITTWIN_M5_LOAD(rank[4] + x + 1),
              s4_2 = KITTWIN_M5_LOAD(rank[4] + x + 2), s4_3 = KITTWIN_M5_LOAD(rank[4] + x + 3),
              s4_4 = KITTWIN_M5_LOAD(rank[4] + x + 4);
#include "vision/median5_network.inc"
      if (x + L <= W) {
        KITTWIN_M5_STORE(out + x, median25);
      } else {
        KITTWIN_M5_STORE(tail, median25);
        std::memcpy(out + x, tail, sizeof(uint16_t) * (W - x));
      }
    }
  }
}

// Each inclusion defines its own set of these.
#undef KITTWIN_M5_NAME
#undef KITTWIN_M5_TARGET
#undef KITTWIN_M5_VEC
#undef KITTWIN_M5_LANES
#undef KITTWIN_M5_LOAD
#undef KITTWIN_M5_STORE
#undef MN
#undef MX
