#pragma once
// The process's page faults so far (minor and major), for --stats: on the
// VMs hexray is measured on, a first touch of a 4 KiB page costs 20-40 us,
// often more than the work itself.

#include <sys/resource.h>

namespace hexray {

inline long long page_faults_so_far() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<long long>(usage.ru_minflt + usage.ru_majflt);
}

}  // namespace hexray
