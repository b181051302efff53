// policy_server: the stiffness K for each episode, published on STIFFNESS over LCM.

#include "node/flags.h"
#include "node/run_id.h"
#include "node/process.h"
#include "policy_server/policy_node.h"

int main(int argc, char** argv) {
  davil::Flags flags("policy_server", "Publishes STIFFNESS for each episode from a stiffness source.");
  davil::PolicyNodeOptions o;
  flags.add("lcm-url", o.lcm_url, "LCM bus (keep ttl=0: traffic stays on this host)");
  flags.add("source", "uniform", "fixed (--k), uniform (OIC: each axis drawn per episode from the task seed) or policy (--policy FILE)");
  flags.add("policy", "", "a trained policy file (implies --source policy)");
  flags.add("k", "", "fixed source: kx,ky,kz,kphi,ktheta,kpsi (default 1500,1500,1500,150,150,150)");
  davil::add_run_id_flag(flags);
  flags.add("rate", "50", "fixed and uniform: publication rate in Hz of simulated time (a policy file names its own)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  return davil::run_process("policy_server", [&](const std::atomic<bool>& stop) {
    o.lcm_url = flags.str("lcm-url");
    o.source = davil::parse_stiffness_source(flags.str("source"));
    o.policy_file = flags.str("policy");
    if (!o.policy_file.empty()) o.source = davil::StiffnessSourceKind::kPolicy;
    if (!flags.str("k").empty()) o.fixed_k = davil::parse_stiffness(flags.str("k"));
    o.rate_hz = flags.num("rate");
    o.run_id = davil::run_id_from_flags(flags);
    return davil::run_policy_node(o, stop);
  });
}
