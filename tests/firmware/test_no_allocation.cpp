// configure() and force() must not touch the heap: count every global
// operator new and every malloc-family call while they run.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "malt.h"
#include "malt/malt.hpp"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
void note() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

// Replaced global allocation functions (count, then allocate as usual).
extern "C" void* __libc_malloc(std::size_t);
void* operator new(std::size_t n) {
  note();
  if (void* p = __libc_malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

// glibc's malloc family, wrapped through the __libc_ entry points.
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t a, std::size_t b) {
  note();
  return __libc_calloc(a, b);
}
extern "C" void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}

namespace {
struct Counting {
  Counting() {
    g_allocations = 0;
    g_counting = true;
  }
  ~Counting() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};
}  // namespace

TEST(NoAllocation, CounterWorks) {
  long seen = 0;
  {
    Counting c;
    void* p = std::malloc(16);
    int* q = new int(3);
    seen = c.count();
    delete q;
    std::free(p);
  }
  EXPECT_EQ(seen, 2);
}

TEST(NoAllocation, ConfigureAndForceInEveryAccuracyAndType) {
  double sink = 0;
  long seen = 0;
  {
    Counting c;
    for (int acc = 0; acc < 4; ++acc) {
      for (int shape = 0; shape < static_cast<int>(malt::shape_count); ++shape) {
        malt::Options o;
        o.accuracy = static_cast<malt::Accuracy>(acc);
        malt::Intruder t;
        t.shape = static_cast<malt::Shape>(shape);
        malt::Modeld md;
        malt::Modelf mf;
        malt::Modeld::configure(malt::Soil{}, t, o, md);
        malt::Modelf::configure(malt::Soilf{}, malt::Intruderf{}, o, mf);
        double zs[8] = {-1, 0, 0.01, 0.02, 0.05, 0.1, 1, 1e9};
        malt::ForceResult<double> out[8];
        md.force_batch(zs, out, 8);
        for (double z : zs) sink += md.force(z).force + static_cast<double>(mf.force(static_cast<float>(z)).force);
      }
    }
    // ... and through the C API.
    malt_soil s;
    malt_intruder t;
    malt_options o;
    malt_model m;
    malt_soil_default(&s);
    malt_intruder_default(&t);
    malt_options_default(&o);
    malt_field bad;
    malt_configure(&s, &t, &o, &m, &bad);
    sink += malt_force(&m, 0.02).force;
    seen = c.count();
  }
  EXPECT_EQ(seen, 0);
  EXPECT_GT(sink, 0.0);
}

TEST(NoAllocation, IdentifierConfigureUpdateEstimate) {
  // The identifier's whole life, double and float, C++ and C.
  double sink = 0;
  long seen = 0;
  {
    Counting c;
    malt::Modeld truth;
    malt::Soil s;
    s.cohesion = 800;
    malt::Modeld::configure(s, malt::Intruder{}, malt::Options{}, truth);
    malt::Identifierd id;
    malt::Identifierf idf;
    malt::Identifierd::configure(malt::Soil{}, malt::Intruder{}, malt::Options{}, {}, id);
    malt::Identifierf::configure(malt::Soilf{}, malt::Intruderf{}, malt::Options{}, {}, idf);
    for (int i = 1; i <= 300; ++i) {
      const double z = 0.0003 * i;
      const double f = truth.force(z).force * (1 + 0.01 * ((i * 7919) % 13 - 6) / 6.0);
      id.update(z, f);
      idf.update(static_cast<float>(z), static_cast<float>(f));
      if (i % 10 == 0) sink += id.estimate().friction_angle + static_cast<double>(idf.estimate().friction_angle);
    }
    id.update(std::nan(""), 1.0);
    id.reset();
    malt_soil cs;
    malt_intruder ct;
    malt_options co;
    malt_identifier_config cc;
    malt_identifier cid;
    malt_soil_default(&cs);
    malt_intruder_default(&ct);
    malt_options_default(&co);
    malt_identifier_config_default(&cc);
    malt_identifier_configure(&cs, &ct, &co, &cc, &cid, nullptr, nullptr);
    for (int i = 1; i <= 50; ++i) malt_identifier_update(&cid, 0.001 * i, truth.force(0.001 * i).force);
    malt_soil_estimate est;
    malt_identifier_estimate(&cid, &est);
    sink += est.friction_angle;
    seen = c.count();
  }
  EXPECT_EQ(seen, 0);
  EXPECT_GT(sink, 0.0);
}
