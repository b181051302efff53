// The 1 kHz path does not allocate: a controller tick (robot model, impedance task, QP build and
// solve, command, metrics) replayed over every state of a real 5 kg episode makes no heap
// allocation (the QP's cut rows are sized up front), counted at malloc, calloc and realloc
// (Eigen allocates through malloc, not operator new).
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "env/episode_runner.h"
#include "env/workspace.h"

namespace {
long g_allocations = 0;
bool g_counting = false;
}  // namespace

// Every heap allocation goes through these: Eigen's aligned_malloc calls malloc directly, so
// hooking operator new alone would miss it. glibc's own entry points do the work.
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* malloc(size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  if (g_counting) ++g_allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  if (g_counting) ++g_allocations;
  return __libc_realloc(p, n);
}
}

void* operator new(size_t n) {
  if (void* p = std::malloc(n ? n : 1)) return p;  // counted in malloc
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, size_t) noexcept { std::free(p); }

namespace davil {
namespace {

TEST(NoAlloc, ControllerTickOverAFiveKgEpisode) {
  EpisodeRunner runner;
  EpisodeConfig c;
  c.task = make_task("chair", 5.0, 2);
  std::vector<ArmStateView> states;
  states.reserve(10000);
  Plan plan;
  c.on_tick = [&](int64_t, const PlanSample&, const Scene& s) { states.push_back(view_of(s.state())); };
  FixedStiffness K(default_stiffness());
  Scene& sc = runner.scene("chair", 5.0);
  StartState start = sc.standard_start();
  c.task.start.to7(start.object_pose.data());
  sc.reset(start);
  ArmStateView first = view_of(sc.state());
  plan = make_plan(c.task, runner.grasps(), tool_poses(sc.state()), c.timing);
  EpisodeResult r = runner.run(c, K);
  ASSERT_FALSE(r.metrics.dropped());  // a real 5 kg carry (the far goal need not end within 3 cm)

  TaskController ctl(runner.model(), TaskControllerConfig{});
  ctl.start(plan, first);
  StiffnessPair k{default_stiffness(), default_stiffness()};
  ControlOutput out;
  ctl.step(first, k, &out);  // warm up buffers
  g_allocations = 0;
  g_counting = true;
  for (const ArmStateView& v : states) ctl.step(v, k, &out);
  g_counting = false;
  std::printf("%zu controller ticks, %ld heap allocations\n", states.size(), g_allocations);
  EXPECT_EQ(g_allocations, 0);  // the QP's cut rows are allocated up front
  // The hooks see Eigen's heap: a dynamic vector allocates through malloc.
  g_allocations = 0;
  g_counting = true;
  Eigen::VectorXd probe(1000);
  probe.setZero();
  g_counting = false;
  EXPECT_GE(g_allocations, 1);
  EXPECT_EQ(probe.sum(), 0.0);
  EXPECT_GT(states.size(), 9000u);
}

}  // namespace
}  // namespace davil
