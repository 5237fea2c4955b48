#include "search/TimedToGo.h"

#include "search/ArcCosts.h"

#include <algorithm>

namespace passage::core {

int TimedToGo::spanAt(double t_s) const
{
    const auto it = std::upper_bound(cuts_s.begin(), cuts_s.end(), t_s);
    return std::max(0, static_cast<int>(it - cuts_s.begin()) - 1);
}

void TimedToGo::leastOver(int node, double from_s, double to_s, double* out) const
{
    const size_t K = lambdas.size();
    if (node == target) {
        std::fill(out, out + K, from_s <= limit_s ? 0.0 : kInfinity);
        return;
    }
    std::fill(out, out + K, kInfinity);
    const size_t v = static_cast<size_t>(node);
    const int first = firstSpan[v], count = spanCount[v];
    if (count == 0)
        return;
    const int lo = std::max(first, spanAt(from_s));
    const int hi = std::min(first + count - 1, spanAt(to_s));
    for (int j = lo; j <= hi; ++j) {
        const double* row = reduced.data() + offset[v] + static_cast<size_t>(j - first) * K;
        for (size_t k = 0; k < K; ++k)
            out[k] = std::min(out[k], row[k]);
    }
}

} // namespace passage::core
