#include "wheelchair_nav/common/thread_cpu_time.hpp"

#include <ctime>

namespace wheelchair_nav {

double threadCpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

}  // namespace wheelchair_nav
