// The one place the numerics start threads. A thread other than the caller's
// frees MPFR's per-thread caches when it ends (valgrind would report them
// otherwise); whoever computes with MPFR on it opens its own exponent scope,
// since MPFR's exponent range is per thread.
#pragma once

#include <functional>

namespace pdvr
{

// The number of threads a request for `requested` gets: requested itself
// when positive, else every hardware thread (at least 1). The VTK layer
// passes its per-MPI-rank share here.
int ResolveThreadCount(int requested);

// Runs body(index) for index 0 .. threads-1 at once, index 0 on the caller's
// thread, and returns when all have ended.
void RunOnThreads(int threads, const std::function<void(int index)>& body);

} // namespace pdvr
