#include "oracle/continuous/first_contact.hpp"

namespace fixdec::oracle {

std::optional<double> first_contact(const std::vector<Polynomial>& candidates,
                                    const std::function<bool(RealRoot&)>& holds, ContactSearch mode)
{
    std::optional<double> best;
    for (const auto& q : candidates) {
        if (q.is_zero()) continue;
        for (auto& root : roots_in_unit_interval(q)) {  // ascending
            if (best && root.lower() >= *best) break;
            if (!holds(root)) continue;
            const double t = root.approximate();
            if (!best || t < *best) best = t;
            if (mode == ContactSearch::any) return best;
            break;
        }
    }
    return best;
}

}  // namespace fixdec::oracle
