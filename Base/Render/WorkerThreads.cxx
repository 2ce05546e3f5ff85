#include "WorkerThreads.h"

#include "MpfrArithmetic.h"

#include <thread>
#include <vector>

namespace pdvr
{

int ResolveThreadCount(int requested)
{
  if (requested > 0)
  {
    return requested;
  }
  const unsigned hardware = std::thread::hardware_concurrency();
  return hardware > 0 ? static_cast<int>(hardware) : 1;
}

void RunOnThreads(int threads, const std::function<void(int index)>& body)
{
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
  {
    pool.emplace_back([&body, t]() {
      body(t);
      ReleaseThreadCaches();
    });
  }
  body(0);
  for (auto& th : pool)
  {
    th.join();
  }
}

} // namespace pdvr
