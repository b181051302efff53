// Our Eigen network (rl/) against the same network in libtorch (Debian libtorch-dev), on the
// policy's sizes: 69 inputs, a 4-layer tanh extractor of 64, 5-layer heads (policy: 93 logits,
// value: 1). Measured in one run, both on one thread (a decision is batch 1; training threads
// run rollouts):
//   decision : batch-1 forward of extractor + policy head
//   update   : one minibatch of 64 - forward of both heads, a loss, backward, Adam step
// Built only where libtorch-dev is installed (find_package(Torch)); not part of the project's
// dependencies. usage: torch_mlp_bench [repeats]
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/ppo.h"

using Clock = std::chrono::steady_clock;

template <class F>
double median_us(int n, F f) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) {
    auto t0 = Clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

torch::nn::Sequential mlp(std::vector<int> sizes, bool last_tanh) {
  torch::nn::Sequential s;
  for (size_t i = 0; i + 1 < sizes.size(); ++i) {
    s->push_back(torch::nn::Linear(sizes[i], sizes[i + 1]));
    if (i + 2 < sizes.size() || last_tanh) s->push_back(torch::nn::Tanh());
  }
  return s;
}

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  torch::set_num_threads(1);
  std::printf("libtorch %s, 1 thread; Eigen %d.%d.%d\n", TORCH_VERSION, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION);
  for (auto dtype : {torch::kFloat64, torch::kFloat32}) {
    auto ext = mlp({69, 64, 64, 64, 64}, true), pol = mlp({64, 64, 64, 64, 64, 93}, false), val = mlp({64, 64, 64, 64, 64, 1}, false);
    ext->to(dtype);
    pol->to(dtype);
    val->to(dtype);
    std::vector<torch::Tensor> params;
    for (auto* m : {&ext, &pol, &val})
      for (auto& p : (*m)->parameters()) params.push_back(p);
    torch::optim::Adam opt(params, torch::optim::AdamOptions(1e-3));
    auto x1 = torch::randn({1, 69}, torch::TensorOptions().dtype(dtype));
    auto xb = torch::randn({64, 69}, torch::TensorOptions().dtype(dtype));
    auto target = torch::randn({64, 1}, torch::TensorOptions().dtype(dtype));
    double dec = median_us(n, [&] {
      torch::NoGradGuard g;
      auto z = pol->forward(ext->forward(x1));
      (void)z.argmax(1);
    });
    double upd = median_us(n / 4, [&] {
      opt.zero_grad();
      auto f = ext->forward(xb);
      auto loss = torch::log_softmax(pol->forward(f), 1).select(1, 0).mean() + (val->forward(f) - target).pow(2).mean();
      loss.backward();
      opt.step();
    });
    std::printf("libtorch %s: decision %.1f us, update (minibatch 64) %.1f us\n", dtype == torch::kFloat64 ? "double" : "float ",
                dec, upd);
  }
  davil::rl::NetShape shape{69, {64, 64, 64, 64}, {64, 64, 64, 64}, {17, 17, 17, 14, 14, 14}};
  davil::rl::ActorCritic net(shape, 1);
  std::mt19937_64 rng(2);
  Eigen::VectorXd x1(69);
  for (int i = 0; i < 69; ++i) x1[i] = davil::rl::normal(rng);
  double dec = median_us(n, [&] { (void)net.act(x1, rng, true, false); });
  Eigen::MatrixXd xb(69, 64);
  for (int j = 0; j < 64; ++j)
    for (int i = 0; i < 69; ++i) xb(i, j) = davil::rl::normal(rng);
  std::vector<std::vector<int>> act(64, std::vector<int>(6, 3));
  Eigen::VectorXd olp = Eigen::VectorXd::Constant(64, -12), adv = Eigen::VectorXd::Ones(64), ret = Eigen::VectorXd::Zero(64);
  davil::rl::Adam adam;
  auto params = net.params();
  davil::rl::PpoConfig cfg;
  double upd = median_us(n / 4, [&] {
    net.zero_grad();
    davil::rl::ppo_loss(net, xb, act, olp, adv, ret, cfg, true);
    davil::rl::Adam::clip_grad_norm(params, 0.5);
    adam.step(params, 1e-3);
  });
  std::printf("Eigen (ours, double): decision %.1f us, update (minibatch 64, full PPO loss) %.1f us\n", dec, upd);
  return 0;
}
