#include "search/TimedToGo.h"

#include "search/ArcCosts.h"

#include <algorithm>
#include <cmath>

namespace passage::core {

int TimedToGo::spanAt(double t_s) const
{
    if (step_s > 0.0) {
        // Evenly spaced: the index from the step, then set right against
        // the cuts themselves where rounding put it one off.
        const int last = static_cast<int>(cuts_s.size()) - 1;
        if (!(t_s >= cuts_s.front()))
            return 0;
        if (t_s >= cuts_s.back())
            return last;
        int j = std::min(last, static_cast<int>((t_s - cuts_s.front()) / step_s));
        while (j > 0 && cuts_s[static_cast<size_t>(j)] > t_s)
            --j;
        while (j < last && cuts_s[static_cast<size_t>(j) + 1] <= t_s)
            ++j;
        return j;
    }
    const auto it = std::upper_bound(cuts_s.begin(), cuts_s.end(), t_s);
    return std::max(0, static_cast<int>(it - cuts_s.begin()) - 1);
}

void TimedToGo::setCuts(std::vector<double> cuts)
{
    cuts_s = std::move(cuts);
    step_s = 0.0;
    if (cuts_s.size() < 2)
        return;
    const double step = (cuts_s.back() - cuts_s.front()) / static_cast<double>(cuts_s.size() - 1);
    for (size_t j = 1; j < cuts_s.size(); ++j)
        if (!(std::fabs(cuts_s[j] - cuts_s[j - 1] - step) <= 1e-6 * step))
            return;
    step_s = step;
}

bool TimedToGo::statesOver(int node, double from_s, double to_s, double* out, int& lo, int& hi) const
{
    const size_t K = lambdas.size();
    if (node == target) {
        std::fill(out, out + K, from_s <= limit_s ? 0.0 : kInfinity);
        return false;
    }
    std::fill(out, out + K, kInfinity);
    const size_t v = static_cast<size_t>(node);
    const int first = firstSpan[v], count = spanCount[v];
    lo = std::max(first, spanAt(from_s)) - first;
    hi = std::min(first + count - 1, spanAt(to_s)) - first;
    return count > 0 && lo <= hi;
}

void TimedToGo::leastOver(int node, double from_s, double to_s, double* out) const
{
    const size_t K = lambdas.size();
    int lo = 0, hi = -1;
    if (!statesOver(node, from_s, to_s, out, lo, hi))
        return;
    const size_t v = static_cast<size_t>(node);
    for (int j = lo; j <= hi; ++j) {
        const float* row = reduced.data() + offset[v] + static_cast<size_t>(j) * K;
        for (size_t k = 0; k < K; ++k)
            out[k] = std::min(out[k], static_cast<double>(row[k]));
    }
    for (size_t k = 0; k < K; ++k)
        out[k] += base[v * K + k];
}

} // namespace passage::core
