#include "app/backends/operator_gate.hpp"

#include <chrono>

namespace ptnav::app {

std::int64_t epoch_us_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

void OperatorGate::set(GateLevel l) {
  const int v = static_cast<int>(l);
  const int before = level.exchange(v, std::memory_order_acq_rel);
  if (before != v && (l == GateLevel::kStop || l == GateLevel::kSettle)) stop_epoch_us.store(epoch_us_now());
}

}  // namespace ptnav::app
