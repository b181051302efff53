// The evaluation protocol (paper §IV, Table I): which episodes, with which method, in which
// order. One fixed, seeded goal set (seeds first_seed .. first_seed + goals - 1, the same goals
// for every method and mass) so every method is measured on the same episodes.
//   ideal: every object x 4 masses x `goals` goals x {ours, oic, ic, rl+ic, ours-no-ema,
//          best-fixed, ic-osc}; plus the all-objects policies (ours-all, ours-no-ema-all,
//          rl+ic-all) on every object at 1 kg.
//   real:  every object x 4 masses x `real_goals` goals x {ours, oic, best-fixed, ic}.
// The order is goal-major (goal, object, mass, condition, method), so a run stopped part way has
// a balanced sample of every cell, and consecutive episodes share a scene.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "env/episode_csv.h"
#include "policy/stiffness_source.h"

namespace davil {

// How one method gets its stiffness and which law it runs.
struct EvalMethod {
  std::string law = "qp";      // qp | ic | ic-osc
  StiffnessSourceKind source = StiffnessSourceKind::kFixed;
  Vector6d k = Vector6d::Zero();  // fixed
  std::string policy;          // policy file, relative to the protocol's root
  // Its line of the protocol's fingerprint: condition, object, method, law, and the K, "uniform"
  // or the policy file with its checksum. Equal lines: the method's episodes give equal rows.
  std::string fingerprint;
};

struct EvalEpisode {
  size_t index = 0;  // position in the protocol's order
  std::string method, object, condition;
  double mass = 0;
  int64_t seed = 0;
  int grasp = 0;
  std::string key() const;  // == EpisodeRow::key() of its row
};

struct ProtocolOptions {
  int goals = 100, real_goals = 25;
  int64_t first_seed = 20001;  // never drawn by training (>= 2^40), validation, held-out or landscape
  std::string root;            // repository root: policies/ and results/landscape/ under it
  // A subset (tests, a quick look); empty: all six objects, all four masses.
  std::vector<std::string> objects;
  std::vector<double> masses;
};

class Protocol {
 public:
  // Reads the best fixed K table and checks every policy file is there; throws
  // std::runtime_error naming what is missing.
  explicit Protocol(const ProtocolOptions& options);
  const std::vector<EvalEpisode>& episodes() const { return episodes_; }
  const EvalMethod& method(const EvalEpisode& e) const;
  // Everything the results depend on: options, methods, K values, policy file checksums. A run
  // resumes only into a directory written under the same fingerprint.
  const std::string& fingerprint() const { return fingerprint_; }
  const ProtocolOptions& options() const { return options_; }
  // The episodes of shard i of n (0-based): every n-th in protocol order, starting at i.
  std::vector<EvalEpisode> shard(int i, int n) const;
  // The protocol index of a row, or -1 when the row is not part of this protocol.
  long index_of(const EpisodeRow& row) const;

 private:
  std::string method_key(const std::string& method, const std::string& condition, const std::string& object) const;
  ProtocolOptions options_;
  std::vector<EvalEpisode> episodes_;
  std::map<std::string, EvalMethod> methods_;  // by method_key
  std::map<std::string, size_t> index_;        // by EvalEpisode::key
  std::string fingerprint_;
};

// "I/N" with 1 <= I <= N (as users write it) -> {I - 1, N}; throws std::invalid_argument.
std::pair<int, int> parse_shard(const std::string& text);

// Two rows of one episode give the same result: equal in every column but the measured wall_s.
bool same_result(EpisodeRow a, EpisodeRow b);

// Joins episode CSVs (shards, or a resumed run's file) into one list in protocol order. The same
// episode in two inputs must agree in every column but wall_s (else std::runtime_error naming
// it); rows outside the protocol are an error. `missing` receives how many protocol episodes
// none of the inputs holds.
std::vector<EpisodeRow> merge_episode_rows(const Protocol& protocol, const std::vector<std::vector<EpisodeRow>>& inputs,
                                           size_t* missing);

}  // namespace davil
