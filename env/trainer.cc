#include "env/trainer.h"

#include "env/rollout_recorder.h"
#include "env/stiffness_choice.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <atomic>
#include <mutex>
#include <thread>

#include "robot/stiffness_bins.h"
#include "env/policy_stiffness.h"
#include "env/workspace.h"

namespace davil {

std::vector<std::string> all_objects() { return {"chair", "crate", "laptop", "monitor", "stockpot", "stool"}; }

TrainPaths TrainPaths::for_output(const std::string& out) {
  std::string stem = out;
  size_t dot = out.rfind('.'), slash = out.rfind('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash)) stem = out.substr(0, dot);
  return {out, stem + ".ckpt", stem + ".log.csv", stem + ".manifest"};
}

namespace {

uint64_t mix(uint64_t a, uint64_t b, uint64_t c) {
  // splitmix64 over the three inputs: independent streams per (seed, update, episode).
  auto sm = [](uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
  };
  return sm(sm(sm(a) ^ b) ^ c);
}

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* kLogHeader =
    "update,env_steps,episodes,wall_s,steps_per_s,mean_return,tracking_error,carry_error,success_rate,drop_rate,"
    "infeasible_fraction,mean_k_trans,mean_k_rot,policy_loss,value_loss,entropy,approx_kl,clip_fraction,"
    "explained_variance,grad_norm,eval_tracking,oic_tracking,approx_kl_mean,clip_fraction_mean,epochs_run,learning_rate";

std::string log_row(const UpdateRow& r) {
  // approx_kl and clip_fraction: the last epoch's means (as the first logs had them); the _mean
  // columns: over every minibatch of every epoch run (Stable-Baselines3's figures).
  char b[1000];
  std::snprintf(b, sizeof b,
                "%lld,%lld,%lld,%.3f,%.2f,%.6g,%.6g,%.6g,%.4f,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,"
                "%.6g,%.6g,%d,%.6g",
                (long long)r.update, (long long)r.env_steps, (long long)r.episodes, r.wall_s, r.steps_per_s, r.mean_return,
                r.tracking_error, r.carry_error, r.success_rate, r.drop_rate, r.infeasible_fraction, r.mean_k_trans,
                r.mean_k_rot, r.stats.loss.policy, r.stats.loss.value, r.stats.loss.entropy, r.stats.loss.approx_kl,
                r.stats.loss.clip_fraction, r.stats.explained_variance, r.stats.grad_norm, r.eval_tracking, r.oic_tracking,
                r.stats.loss_mean.approx_kl, r.stats.loss_mean.clip_fraction, r.stats.epochs_run, r.stats.learning_rate);
  return b;
}

// The cells of a learning-log row.
std::vector<std::string> log_cells(const std::string& line) {
  std::vector<std::string> c;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
  return c;
}

// The (update, eval_tracking) of a log's scored rows (the plateau rule's history on resume).
std::vector<std::pair<int64_t, double>> validation_history(const std::string& path) {
  std::vector<std::pair<int64_t, double>> v;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::vector<std::string> c = log_cells(line);
    if (c.size() <= 20) continue;
    char* end = nullptr;
    const double x = std::strtod(c[20].c_str(), &end);
    if (end != c[20].c_str() && std::isfinite(x)) v.push_back({std::strtoll(c[0].c_str(), nullptr, 10), x});
  }
  return v;
}

// A log's rows of updates <= last without the wall-clock columns (wall_s, steps_per_s): what a
// run again must reproduce.
std::vector<std::string> log_results(const std::string& path, int64_t last) {
  std::vector<std::string> out;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> c = log_cells(line);
    if (c.empty() || std::strtoll(c[0].c_str(), nullptr, 10) > last) break;
    std::string kept;
    for (size_t k = 0; k < c.size(); ++k)
      if (k != 3 && k != 4) kept += c[k] + ",";
    out.push_back(kept);
  }
  return out;
}

// Keeps the header and the rows of updates <= last (a resumed run rewrites what came after).
void trim_log(const std::string& path, int64_t last) {
  std::ifstream in(path);
  std::string line, kept = std::string(kLogHeader) + "\n";
  bool first = true;
  while (std::getline(in, line)) {
    if (first) {
      first = false;
      continue;
    }
    if (line.empty() || in.eof()) break;  // a row cut off mid-write has no newline
    if (std::stoll(line.substr(0, line.find(','))) <= last) kept += line + "\n";
  }
  in.close();
  std::ofstream out(path, std::ios::trunc);
  out << kept;
}

std::map<std::string, std::string> option_meta(const TrainOptions& o) {
  std::string masses;
  for (double m : o.masses) masses += (masses.empty() ? "" : ",") + std::to_string(m);
  return {{"object", o.object}, {"law", o.law}, {"condition", o.condition}, {"seed", std::to_string(o.seed)},
          {"no_ema", o.no_ema ? "1" : "0"}, {"masses", masses}};
}

}  // namespace

struct Trainer::Slot {
  EpisodeRunner runner;
  Workspace workspace;
  std::map<std::string, WorkspaceBox> boxes = load_workspace(default_workspace_path());
};

Trainer::Trainer(const TrainOptions& options, const TrainPaths& paths, const std::string& resume)
    : opt_(options), paths_(paths) {
  if (opt_.masses.empty()) opt_.masses = opt_.object == "all" ? std::vector<double>{1.0} : std::vector<double>{0.5, 1, 2.5, 5};
  if (opt_.law != "qp" && opt_.law != "ic") throw std::invalid_argument("--law must be qp or ic (RL+IC), not '" + opt_.law + "'");
  ArmCondition::by_name(opt_.condition);  // throws naming the valid conditions
  if (opt_.object != "all") GraspTable::load(GraspTable::default_path()).pairs(opt_.object);  // throws naming the valid objects
  if (opt_.jobs < 1) throw std::invalid_argument("--jobs must be at least 1");
  if (opt_.steps < 1) throw std::invalid_argument("--steps must be at least 1");
  for (double m : opt_.masses)
    if (!(m > 0 && m <= 10)) throw std::invalid_argument("training masses must be in (0, 10] kg");
  cfg_ = TrainConfig::load(opt_.config_path.empty() ? default_train_config_path() : opt_.config_path);
  if (opt_.no_ema) cfg_.reward.w_ema = 0;
  if (resume.empty()) {
    file_ = new_policy_file(cfg_, mix(opt_.seed, 0xabcdef, 0));
    fresh_ = true;
  } else {
    file_ = rl::load_policy_file(resume);
    Policy::check_matches_build(file_, resume);
    if (file_.kind != "checkpoint") throw std::runtime_error("'" + resume + "' is a policy, not a training checkpoint");
    if (file_.config_text != cfg_.canonical())
      throw std::runtime_error("checkpoint '" + resume + "' was trained with another config (hash " +
                               rl::hex64(rl::fnv1a(file_.config_text.data(), file_.config_text.size())) + ")");
    for (const auto& [k, v] : option_meta(opt_))
      if (file_.meta[k] != v)
        throw std::runtime_error("checkpoint '" + resume + "' has " + k + " = '" + file_.meta[k] + "', the command says '" + v + "'");
    update_ = std::stoll(file_.meta.at("update"));
    env_steps_ = std::stoll(file_.meta.at("env_steps"));
    episodes_ = std::stoll(file_.meta.at("episodes"));
    wall_before_ = std::stod(file_.meta.at("wall_s"));
    oic_tracking_ = std::stod(file_.meta.at("oic_tracking"));
    trim_log(paths_.log, update_);
    for (const auto& [u, x] : validation_history(paths_.log)) {
      validation_updates_.push_back(u);
      validation_.push_back(x);
    }
  }
  file_.norm.clip = cfg_.obs_clip;
  for (int j = 0; j < opt_.jobs; ++j) slots_.push_back(std::make_unique<Slot>());
}

Trainer::~Trainer() = default;

rl::PolicyFile new_policy_file(const TrainConfig& cfg, uint64_t seed) {
  const StiffnessBins& bins = cfg.stiffness_bins == "extended" ? StiffnessBins::policy() : StiffnessBins::first();
  rl::PolicyFile f;
  f.kind = "checkpoint";
  f.shape = {observation_size(cfg.observe_goal != 0), cfg.extractor, cfg.head, {}};
  for (int a = 0; a < 6; ++a) f.shape.bins.push_back(bins.count(a));
  f.bin_values.assign(bins.values.begin(), bins.values.end());
  f.rate_hz = cfg.policy_rate_hz;
  f.config_text = cfg.canonical();
  f.norm = rl::RunningNorm(f.shape.obs_dim, cfg.obs_clip);
  f.net = rl::ActorCritic(f.shape, seed);
  if (cfg.init_bin_spread > 0) {
    Eigen::VectorXd& b = f.net.mlps()[1]->layers().back().b;
    int o = 0;
    for (int a = 0; a < 6; ++a) {
      const int n = bins.count(a), mid = StiffnessBins::prior_index(bins.values[a], a, cfg.init_bin_center);
      for (int i = 0; i < n; ++i) b[o + i] = -double((i - mid) * (i - mid)) / (2 * cfg.init_bin_spread * cfg.init_bin_spread);
      o += n;
    }
  }
  return f;
}

Task Trainer::draw_task(int64_t update, int episode, Slot& slot) const {
  std::mt19937_64 rng(mix(opt_.seed, uint64_t(update), uint64_t(episode)));
  const std::vector<std::string> objs = objects();
  std::string object = objs[rng() % objs.size()];
  double mass = opt_.masses[rng() % opt_.masses.size()];
  int pair = int(rng() % slot.runner.grasps().pairs(object).size());
  int64_t seed = kTrainSeedBase + int64_t(rng() & ((uint64_t(1) << 40) - 1));
  return make_task(slot.workspace, slot.boxes.at(object), object, mass, seed, pair, episode);
}

namespace {
struct EpisodeOut {
  rl::Rollout rollout;
  std::vector<Eigen::VectorXd> raw;
  EpisodeMetrics metrics;
  double ret = 0, mean_kt = 0, mean_kr = 0;
};
}  // namespace

// Runs episode(slot, i) for i in [0, n) on every slot's thread; the first error is rethrown.
void Trainer::parallel_episodes(int n, const std::function<void(Slot&, int)>& episode) {
  std::atomic<int> next{0};
  std::vector<std::thread> th;
  std::string error;
  std::mutex mu;
  for (auto& slot : slots_)
    th.emplace_back([&, s = slot.get()] {
      try {
        for (int i = next++; i < n; i = next++) episode(*s, i);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> l(mu);
        error = e.what();
        next = n;
      }
    });
  for (auto& t : th) t.join();
  if (!error.empty()) throw std::runtime_error(error);
}

std::vector<std::string> Trainer::objects() const {
  return opt_.object == "all" ? all_objects() : std::vector<std::string>{opt_.object};
}

double Trainer::validation_tracking(const StiffnessChoice& choice) {
  const int n = validation_goals();
  std::vector<double> err(size_t(n), 0);
  const std::vector<std::string> objs = objects();
  parallel_episodes(n, [&](Slot& s, int i) {
    const std::string& object = objs[size_t(i) % objs.size()];
    double mass = opt_.masses[size_t(i / int(objs.size())) % opt_.masses.size()];
    EpisodeConfig c;
    c.task = make_task(s.workspace, s.boxes.at(object), object, mass, kValidationSeedBase + i, 0, i);
    c.condition = ArmCondition::by_name(opt_.condition);
    c.controller.law = opt_.law;
    StiffnessSources sources;  // its own: one per thread
    StiffnessSource& src = sources.get(choice);
    err[size_t(i)] = s.runner.run(c, src).metrics.tracking_error();
  });
  double sum = 0;
  for (double e : err) sum += e / n;
  return sum;
}

UpdateRow Trainer::run(const std::function<void(const UpdateRow&)>& progress) {
  const double t_start = now_s();
  prev_wall_ = wall_before_;
  if (fresh_) std::ofstream(paths_.log, std::ios::trunc) << kLogHeader << "\n";
  fresh_ = false;
  if (opt_.eval_every > 0 && std::isnan(oic_tracking_)) oic_tracking_ = validation_tracking(StiffnessChoice::uniform());
  const PlateauRule rule{opt_.until_plateau, cfg_.plateau_min_points, cfg_.plateau_window};
  auto stop_if_plateaued = [&] {
    if (opt_.until_plateau > 0 && plateaued(validation_, rule))
      stopped_by_ = "plateau: validation tracking did not improve by " + std::to_string(opt_.until_plateau) +
                    (rule.window > 0 ? " in the mean of the last " + std::to_string(rule.window) + " of "
                                     : " over the last quarter of ") +
                    std::to_string(validation_.size()) + " validations";
    return !stopped_by_.empty();
  };
  stop_if_plateaued();  // a finished run resumed (killed before its manifest) goes no further
  UpdateRow row;
  auto halted = [&] { return opt_.halt_after_update > 0 && update_ >= opt_.halt_after_update; };
  while (stopped_by_.empty() && env_steps_ < opt_.steps && !halted()) {
    const int E = cfg_.episodes_per_update;
    std::vector<EpisodeOut> outs(static_cast<size_t>(E));
    const Policy policy(file_);
    const int64_t u = update_;
    parallel_episodes(E, [&](Slot& s, int j) {
      EpisodeOut& o = outs[size_t(j)];
      EpisodeConfig c;
      c.task = draw_task(u, j, s);
      c.condition = ArmCondition::by_name(opt_.condition);
      c.controller.law = opt_.law;
      c.stop_when_dropped = true;
      PolicyStiffness src(policy, false);  // its own copy: one per thread
      RolloutRecorder recorder(cfg_.reward, policy.period_ticks(), &o.rollout, &o.raw);
      src.observe(&recorder);
      EpisodeResult r = s.runner.run(c, src);
      recorder.finish(r.metrics);
      o.metrics = r.metrics;
      o.ret = recorder.reward().total();
      for (const Vector6d& k : src.k_trace()) {
        o.mean_kt += k.head<3>().mean() / double(src.k_trace().size());
        o.mean_kr += k.tail<3>().mean() / double(src.k_trace().size());
      }
    });

    rl::Rollout batch;
    std::vector<Eigen::VectorXd> raw;
    row = UpdateRow();
    for (const EpisodeOut& o : outs) {
      batch.append(o.rollout);
      raw.insert(raw.end(), o.raw.begin(), o.raw.end());
      row.mean_return += o.ret / E;
      row.tracking_error += o.metrics.tracking_error() / E;
      row.carry_error += o.metrics.carry_error() / E;
      row.success_rate += (o.metrics.success() ? 1.0 : 0.0) / E;
      row.drop_rate += (o.metrics.dropped() ? 1.0 : 0.0) / E;
      row.infeasible_fraction += double(o.metrics.infeasible_ticks()) / double(std::max<int64_t>(1, o.metrics.ticks())) / E;
      row.mean_k_trans += o.mean_kt / E;
      row.mean_k_rot += o.mean_kr / E;
    }
    Eigen::MatrixXd rawm(file_.shape.obs_dim, Eigen::Index(raw.size()));
    for (size_t i = 0; i < raw.size(); ++i) rawm.col(Eigen::Index(i)) = raw[i];
    row.stats = rl::ppo_update(file_.net, file_.adam, batch, cfg_.ppo, mix(opt_.seed, uint64_t(u), 0x5eed),
                               double(env_steps_) / double(opt_.steps));
    file_.norm.update(rawm);  // after the update: the batch was collected and learned with the old statistics
    ++update_;
    env_steps_ += int64_t(batch.size());
    episodes_ += E;
    row.update = update_;
    row.env_steps = env_steps_;
    row.episodes = episodes_;
    row.wall_s = wall_before_ + (now_s() - t_start);
    row.steps_per_s = double(batch.size()) / std::max(1e-9, row.wall_s - prev_wall_);
    prev_wall_ = row.wall_s;
    if (opt_.eval_every > 0 && (update_ % opt_.eval_every == 0 || env_steps_ >= opt_.steps)) {
      const Policy greedy(file_);
      row.eval_tracking = validation_tracking(StiffnessChoice::learned(greedy));
      row.oic_tracking = oic_tracking_;
      row.wall_s = wall_before_ + (now_s() - t_start);
      prev_wall_ = row.wall_s;
    }
    {
      std::ofstream log(paths_.log, std::ios::app);
      log << log_row(row) << "\n";
    }
    write_checkpoint(row);
    if (opt_.until_plateau > 0 && !std::isnan(row.eval_tracking)) {
      validation_.push_back(row.eval_tracking);
      validation_updates_.push_back(update_);
      // The newest network within the rule's fraction of the best is the one exported; written
      // now, since the checkpoint moves on.
      if (exported_index(validation_, opt_.until_plateau) == int(validation_.size()) - 1) write_policy();
    }
    if (progress) progress(row);
    if (stop_if_plateaued()) break;
  }
  if (opt_.halt_after_update > 0) return row;
  if (row.update == 0) {  // resumed with nothing left to train: the checkpoint's figures
    row.update = update_, row.env_steps = env_steps_, row.episodes = episodes_, row.wall_s = wall_before_;
    row.eval_tracking = validation_.empty() ? NAN : validation_.back();
  }
  keep_exported();
  write_manifest(row);
  return row;
}

void Trainer::keep_exported() {
  const int i = opt_.until_plateau > 0 ? exported_index(validation_, opt_.until_plateau) : -1;
  if (i < 0 || validation_updates_[size_t(i)] == update_) {
    write_policy();  // no rule, or the exported network is the current one
    return;
  }
  const int64_t want = validation_updates_[size_t(i)];
  try {
    if (rl::load_policy_file(paths_.policy).meta.at("update") == std::to_string(want)) return;
  } catch (const std::exception&) {
  }
  // Not on disk (a run begun before networks were exported this way): the same run again,
  // checked against the run's log.
  std::fprintf(stderr, "%s: the exported network (update %lld) is not on disk; running the run again up to it\n",
               paths_.policy.c_str(), (long long)want);
  regenerate(want);
}

void Trainer::regenerate(int64_t update) {
  TrainOptions o = opt_;
  o.halt_after_update = update;
  const TrainPaths tmp = TrainPaths::for_output(paths_.policy + ".regenerate.bin");
  std::string resume;  // a regeneration stopped part way (its checkpoint committed) continues
  try {
    if (std::stoll(rl::load_policy_file(tmp.checkpoint).meta.at("update")) <= update) resume = tmp.checkpoint;
  } catch (const std::exception&) {
  }
  Trainer(o, tmp, resume).run(nullptr);
  // The run again must be the run: every log row up to `update` the same, but the wall clock.
  const std::vector<std::string> was = log_results(paths_.log, update), now = log_results(tmp.log, update);
  for (size_t i = 0; i < std::min(was.size(), now.size()); ++i)
    if (was[i] != now[i])
      throw std::runtime_error("regenerating " + paths_.policy + ": update " + std::to_string(i + 1) +
                               " differs from the run's log (another build or config?):\n  " + was[i] + "\n  " + now[i]);
  rl::PolicyFile ck = rl::load_policy_file(tmp.checkpoint);
  if (ck.meta.at("update") != std::to_string(update))
    throw std::runtime_error("regenerating update " + std::to_string(update) + " of " + paths_.policy + " ended at update " +
                             ck.meta.at("update"));
  ck.kind = "policy";
  ck.adam = rl::Adam();
  rl::save_policy_file(paths_.policy, ck);
  for (const std::string& f : {tmp.policy, tmp.checkpoint, tmp.log}) std::remove(f.c_str());
}

void Trainer::write_manifest(const UpdateRow& last) {
  std::string commit = "unknown";
  if (std::FILE* p = popen("git -C " DAVIL_SOURCE_DIR " rev-parse HEAD 2>/dev/null", "r")) {
    char b[64] = "";
    if (std::fgets(b, sizeof b, p)) commit = std::string(b).substr(0, 40);
    pclose(p);
  }
  std::ofstream m(paths_.manifest, std::ios::trunc);
  m << "# " << paths_.policy << ": trained by the command below; re-running it (any --jobs, resumed or not) gives the same weights bit for bit on this build\n";
  m << "command: " << opt_.command << "\n";
  for (const auto& [k, v] : option_meta(opt_)) m << k << ": " << v << "\n";
  m << "steps: " << env_steps_ << "\nupdates: " << update_ << "\nepisodes: " << episodes_ << "\n";
  m << "stopped_by: " << (stopped_by_.empty() ? "the --steps cap" : stopped_by_) << "\n";
  m << "config_hash: " << rl::hex64(rl::fnv1a(file_.config_text.data(), file_.config_text.size())) << "\n";
  m << "source_commit: " << commit << "\n";
  char b[200];
  const int i = opt_.until_plateau > 0 ? exported_index(validation_, opt_.until_plateau) : -1;
  const double exported = i < 0 ? last.eval_tracking : validation_[size_t(i)];
  std::snprintf(b, sizeof b, "wall_s: %.0f\nthreads: %d\nvalidation_tracking_m: %.6f\noic_validation_tracking_m: %.6f\n",
                last.wall_s, opt_.jobs, exported, oic_tracking_);
  m << b;
  if (i >= 0) {
    // validation_tracking_m above is the exported network's; the last update's may differ.
    std::snprintf(b, sizeof b, "exported_update: %lld\nlast_validation_tracking_m: %.6f\n",
                  (long long)validation_updates_[size_t(i)], validation_.back());
    m << b;
  }
  m << "log: " << paths_.log << "\ncheckpoint: " << paths_.checkpoint << "\n";
}

void Trainer::write_checkpoint(const UpdateRow& row) {
  file_.kind = "checkpoint";
  file_.meta = option_meta(opt_);
  file_.meta["update"] = std::to_string(update_);
  file_.meta["env_steps"] = std::to_string(env_steps_);
  file_.meta["episodes"] = std::to_string(episodes_);
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", row.wall_s);
  file_.meta["wall_s"] = b;
  std::snprintf(b, sizeof b, "%.17g", oic_tracking_);
  file_.meta["oic_tracking"] = b;
  file_.meta["command"] = opt_.command;
  rl::save_policy_file(paths_.checkpoint, file_);
}

void Trainer::write_policy() {
  rl::PolicyFile p = file_;
  p.kind = "policy";
  p.adam = rl::Adam();
  rl::save_policy_file(paths_.policy, p);
}

}  // namespace davil
