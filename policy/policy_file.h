// The policy weights file (format 1): a text header, then the parameters as little-endian
// IEEE doubles, then an FNV-1a checksum of everything before it.
//
//   davil-policy 1
//   kind policy|checkpoint
//   obs_dim 69
//   extractor 64 64 64 64           widths of the extractor's Linear layers (tanh after each)
//   head 64 64 64 64                hidden widths of the policy and value heads (tanh), then
//                                   the linear outputs (Σ bins logits; 1 value)
//   bins 17 17 17 14 14 14
//   bin_values <axis> <v0> <v1> ... one line per axis, the stiffness each bin means
//   rate_hz 20                      decisions per second of simulated time
//   config_hash <16 hex digits>     FNV-1a of the canonical training config below
//   config <n>                      then n lines: the training config, canonical key = value
//   meta <key> <value>              free-form provenance and training progress (any number)
//   data <n doubles>
//   <binary: normaliser mean (obs_dim), variance (obs_dim), count (1); for the extractor, the
//    policy head and the value head, each Linear layer's W (column-major) then b; a
//    checkpoint then adds Adam's t (1), m and v (one per parameter)>
//   <8 bytes: FNV-1a 64 of every byte above>
//
// Reading refuses, naming the problem: another format or version, a truncated file, a bad
// checksum, and a header that does not describe the data.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "rl/actor_critic.h"
#include "rl/adam.h"
#include "rl/running_norm.h"

namespace davil::rl {

struct PolicyFile {
  std::string kind = "policy";  // policy | checkpoint (adds the optimiser's state)
  NetShape shape;
  std::vector<std::vector<double>> bin_values;  // per axis
  double rate_hz = 0;
  std::string config_text;  // canonical training config
  RunningNorm norm;
  ActorCritic net;
  Adam adam;                // checkpoint only
  std::map<std::string, std::string> meta;
};

uint64_t fnv1a(const void* data, size_t n, uint64_t h = 1469598103934665603ULL);
std::string hex64(uint64_t v);

// Writes atomically (a temporary file renamed over `path`). Throws std::runtime_error.
void save_policy_file(const std::string& path, PolicyFile& f);
// Throws std::runtime_error naming `path` and what is wrong with it.
PolicyFile load_policy_file(const std::string& path);

}  // namespace davil::rl
