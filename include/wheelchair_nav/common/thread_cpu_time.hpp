#pragma once
// The benchmarks' second clock: CPU time of the calling thread, what the work costs on one
// core whatever else the (possibly shared) machine runs.

namespace wheelchair_nav {

/// CPU time of this thread [ms] since it started.
double threadCpuMs();

}  // namespace wheelchair_nav
