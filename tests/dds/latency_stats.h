// tests/dds/latency_stats.h — percentiles for the DDS benchmark, computed
// the same way for our samples and for ddsperf's.
//
// ddsperf prints one line per second (min, 50%, 90%, 99%, max, cnt over that
// second) and never the samples. To compare like with like, the pooled
// p50/p99 of a run are estimated from those windows for both sides: each
// window's quantile function is taken piecewise-linear through its five
// points, sampled cnt times, and the samples of all windows pooled. Our
// exact pooled percentiles are reported beside the estimate.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace hrp2::dds::bench {

struct Window {
  double min, p50, p90, p99, max;  // us
  std::uint32_t cnt;
};

// ddsperf's own percentile rule (latencystat_print).
inline Window windowOf(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto n = v.size();
  return {v.front(), v[n - (n + 1) / 2], v[n - (n + 9) / 10], v[n - (n + 99) / 100], v.back(),
          static_cast<std::uint32_t>(n)};
}

inline double exactPercentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

struct Pooled {
  double p50 = 0, p99 = 0;
  std::size_t n = 0;
};

inline Pooled pool(const std::vector<Window>& ws) {
  std::vector<double> all;
  for (const Window& w : ws) {
    const double qs[] = {0.0, 0.5, 0.9, 0.99, 1.0};
    const double vs[] = {w.min, w.p50, w.p90, w.p99, w.max};
    for (std::uint32_t i = 0; i < w.cnt; ++i) {
      const double q = (i + 0.5) / w.cnt;
      int k = 0;
      while (k < 3 && q > qs[k + 1]) ++k;
      const double f = (q - qs[k]) / (qs[k + 1] - qs[k]);
      all.push_back(vs[k] + f * (vs[k + 1] - vs[k]));
    }
  }
  Pooled p;
  p.n = all.size();
  if (!all.empty()) {
    p.p50 = exactPercentile(all, 0.5);
    p.p99 = exactPercentile(all, 0.99);
  }
  return p;
}

// Parses ddsperf's "... size S mean Mus min Aus 50% Bus 90% Cus 99% Dus max Eus cnt N" lines.
inline std::vector<Window> parseDdsperf(const std::string& text) {
  std::vector<Window> ws;
  std::size_t pos = 0;
  while ((pos = text.find(" mean ", pos)) != std::string::npos) {
    Window w{};
    double mean = 0;
    unsigned cnt = 0;
    if (std::sscanf(text.c_str() + pos, " mean %lfus min %lfus 50%% %lfus 90%% %lfus 99%% %lfus max %lfus cnt %u", &mean,
                    &w.min, &w.p50, &w.p90, &w.p99, &w.max, &cnt) == 7) {
      w.cnt = cnt;
      ws.push_back(w);
    }
    ++pos;
  }
  return ws;
}

}  // namespace hrp2::dds::bench
