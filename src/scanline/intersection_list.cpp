#include "scanline/intersection_list.h"

#include <algorithm>
#include <tuple>

namespace hexray {

void IntersectionList::sort() {
    std::sort(entries_.begin(), entries_.end(), [](const Intersection& a, const Intersection& b) {
        return std::tie(a.t, a.kind, a.object, a.element) < std::tie(b.t, b.kind, b.object, b.element);
    });
}

}  // namespace hexray
