#include "primitives/intersection_list.h"

#include <algorithm>
#include <tuple>

namespace hexray {

void IntersectionList::sort() {
    const auto before = [](const Intersection& a, const Intersection& b) {
        return std::tie(a.t, a.kind, a.object, a.element) < std::tie(b.t, b.kind, b.object, b.element);
    };
    // A lone volume's walk appends in depth order already (exit before the
    // next cell's entry at a shared face): checking is linear, sorting is not.
    if (!std::is_sorted(entries_.begin(), entries_.end(), before)) std::sort(entries_.begin(), entries_.end(), before);
}

}  // namespace hexray
