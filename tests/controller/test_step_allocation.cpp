// Counts heap allocations with a replaced global operator new: step() must make none.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "snake_dc/controller/directional_compliance_controller.hpp"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

using namespace snake_dc::controller;

TEST(StepAllocation, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* v = new Eigen::VectorXd(100);
  delete v;
  EXPECT_GT(g_allocations.load(), before);  // the counter itself works
}

TEST(StepAllocation, StepDoesNotAllocate) {
  ControllerParams params;
  params.planar = false;
  params.dorsal.gait.amplitude = 0.0;
  DirectionalComplianceController c(params);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(16), tau(16);
  const long before = g_allocations.load();
  for (int k = 0; k < 20000; ++k) {  // 100 s: windows are born and discarded many times
    for (int i = 0; i < 16; ++i) tau[i] = 0.5 * std::sin(0.01 * k + i);
    c.step(k * params.control_period, q, tau);
  }
  c.begin_friction_calibration();
  for (int k = 20000; k < 21000; ++k) c.step(k * params.control_period, q, tau);
  EXPECT_EQ(g_allocations.load(), before);
}
