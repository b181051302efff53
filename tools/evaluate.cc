// evaluate: the evaluation protocol (env/evaluation.h) in one process on both cores, appended
// episode by episode to DIR/episodes.csv (a shard: DIR/shard-I-of-N.csv) and resumed from it: a
// killed run, or one continued on another machine from the committed CSV, loses no finished
// episode. --merge joins shard files (or any files of this protocol) into DIR/episodes.csv in
// protocol order. --traces writes the per-tick traces the stiffness and torque figures use.
// --reuse DIR starts a new run from the rows of an earlier one whose methods did not change
// (env/carry_over.h).
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "env/carry_over.h"
#include "env/evaluation_runner.h"
#include "node/flags.h"

using namespace davil;
namespace fs = std::filesystem;

namespace {
std::string read_file(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// DIR/protocol.txt records what the directory's rows were run under; another protocol is refused.
void claim_directory(const std::string& dir, const Protocol& p) {
  fs::create_directories(dir);
  const std::string path = dir + "/protocol.txt";
  if (fs::exists(path)) {
    if (read_file(path) != p.fingerprint())
      throw std::runtime_error(dir + " holds a run of another protocol (" + path +
                               " differs: other goals, seeds, K or policy files); choose another --out or remove it");
    return;
  }
  std::ofstream(path) << p.fingerprint();
}

std::string hms(double s) {
  char b[32];
  const long t = long(s + 0.5);
  if (t >= 3600) std::snprintf(b, sizeof b, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else std::snprintf(b, sizeof b, "%ldm%02lds", t / 60, t % 60);
  return b;
}

void write_rows(const std::string& path, const std::vector<EpisodeRow>& rows) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << episode_csv_header() << "\n";
    for (const auto& r : rows) out << to_csv(r) << "\n";
  }
  fs::rename(tmp, path);
}

// The rows of an episode CSV; an error names the file as well as the line.
std::vector<EpisodeRow> read_rows(const std::string& path) {
  try {
    return read_episode_csv(path);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": " + e.what() + " (fix or remove the line; every other row is kept)");
  }
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ','))
    if (!cell.empty()) out.push_back(cell);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  Flags flags("evaluate", "Runs the evaluation protocol (Table I and the real-condition table) in one process.");
  flags.add("out", "", "results directory (default: results/eval; with --quick: build/eval-quick)");
  flags.add_bool("quick", "1 goal per cell in both conditions, every method: the end-to-end check CI runs");
  flags.add("goals", "100", "goals per object and mass, ideal condition");
  flags.add("real-goals", "25", "goals per object and mass, real condition (the first of the same goals)");
  flags.add("first-seed", "20001", "seed of the first goal");
  flags.add("objects", "", "comma list: a subset of the objects (default: all six)");
  flags.add("masses", "", "comma list: a subset of the masses in kg (default: 0.5,1,2.5,5)");
  flags.add("jobs", "2", "episodes run at the same time (threads)");
  flags.add("shard", "1/1", "run only shard I of N (every N-th episode from the I-th), into DIR/shard-I-of-N.csv");
  flags.add("merge", "", "comma list of episode CSVs of this protocol: join them into DIR/episodes.csv, run nothing");
  flags.add_bool("traces", "also write DIR/trace_chair.csv: per-tick K, torque and stage of Ours, chair, 5/2.5/0.5 kg");
  flags.add("reuse", "", "an earlier run's directory: into a new run, carry its rows of every method whose inputs (law, K, policy file) are unchanged, after running a sample of them again");
  flags.add("reuse-check", "24", "with --reuse: carried rows run again to check they come out the same (each carried method's first among them)");
  flags.add("root", DAVIL_SOURCE_DIR, "repository root (policies/, results/landscape/)");
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  try {
    const int jobs = int(flags.integer("jobs", 1, 256));
    ProtocolOptions o;
    o.root = flags.str("root");
    o.goals = int(flags.integer("goals"));
    o.real_goals = int(flags.integer("real-goals"));
    o.first_seed = flags.integer("first-seed");
    o.objects = split(flags.str("objects"));
    for (const auto& m : split(flags.str("masses"))) {
      char* end = nullptr;
      o.masses.push_back(std::strtod(m.c_str(), &end));
      if (*end != '\0') throw std::invalid_argument("--masses: '" + m + "' is not a number");
    }
    if (flags.on("quick")) o.goals = 1, o.real_goals = 1;
    std::string dir = flags.str("out");
    if (dir.empty()) dir = flags.on("quick") ? o.root + "/build/eval-quick" : o.root + "/results/eval";
    const Protocol protocol(o);
    const auto [shard_i, shard_n] = parse_shard(flags.str("shard"));

    if (!flags.str("merge").empty()) {
      std::vector<std::vector<EpisodeRow>> inputs;
      for (const auto& f : split(flags.str("merge"))) {
        if (!fs::exists(f)) throw std::runtime_error("--merge: no file '" + f + "'");
        inputs.push_back(read_rows(f));
      }
      size_t missing = 0;
      const auto rows = merge_episode_rows(protocol, inputs, &missing);
      claim_directory(dir, protocol);
      write_rows(dir + "/episodes.csv", rows);
      std::printf("merged: %zu episodes into %s/episodes.csv, %zu of the protocol's %zu missing\n", rows.size(),
                  dir.c_str(), missing, protocol.episodes().size());
      return 0;
    }

    const EvaluationRunner runner(protocol);  // loads (and checks) every policy before any episode
    claim_directory(dir, protocol);
    const std::string csv = shard_n == 1 ? dir + "/episodes.csv"
                                         : dir + "/shard-" + std::to_string(shard_i + 1) + "-of-" + std::to_string(shard_n) + ".csv";
    if (!flags.str("reuse").empty()) {
      // Only into a new run: a resumed one already holds its own rows.
      const std::string from = flags.str("reuse");
      if (shard_n != 1) throw std::runtime_error("--reuse: not with --shard (carry the rows over first, then shard the rest)");
      if (fs::exists(csv)) throw std::runtime_error("--reuse: " + csv + " exists; carry rows only into a new run");
      if (!fs::exists(from + "/protocol.txt") || !fs::exists(from + "/episodes.csv"))
        throw std::runtime_error("--reuse: " + from + " has no protocol.txt and episodes.csv");
      const CarryOver c = carry_over(protocol, read_file(from + "/protocol.txt"), read_rows(from + "/episodes.csv"));
      std::printf("reuse: %zu rows of %zu unchanged methods from %s; %zu methods run anew\n", c.rows.size(), c.kept.size(),
                  from.c_str(), c.rerun.size());
      std::fflush(stdout);
      const std::string bad = check_carried(protocol, runner, c.rows, int(flags.integer("reuse-check", 0, 1 << 20)), jobs);
      if (!bad.empty()) throw std::runtime_error("--reuse: nothing carried: " + bad);
      std::printf("reuse: the sample of carried rows ran again and came out the same\n");
      write_rows(csv, c.rows);
    }
    std::set<std::string> done;
    const bool fresh = !fs::exists(csv);
    if (!fresh) {
      for (const auto& r : read_rows(csv)) {
        if (protocol.index_of(r) < 0) throw std::runtime_error(csv + ": episode " + r.key() + " is not part of this protocol");
        done.insert(r.key());
      }
      drop_partial_line(csv);
    }
    const std::vector<EvalEpisode> mine = protocol.shard(shard_i, shard_n);
    std::vector<EvalEpisode> to_run;
    for (const auto& e : mine)
      if (!done.count(e.key())) to_run.push_back(e);
    std::FILE* out = std::fopen(csv.c_str(), "a");
    if (!out) throw std::runtime_error("cannot open " + csv + " for appending");
    if (fresh) std::fprintf(out, "%s\n", episode_csv_header().c_str());
    std::fflush(out);
    std::printf("evaluate: %zu episodes in this %s, %zu already in %s, %zu to run on %d threads\n", mine.size(),
                shard_n == 1 ? "run" : "shard", mine.size() - to_run.size(), csv.c_str(), to_run.size(),
                jobs);
    std::fflush(stdout);

    const auto t0 = std::chrono::steady_clock::now();
    auto last = t0 - std::chrono::hours(1);
    const bool tty = isatty(2);
    size_t ran = 0, placed = 0, dropped = 0;
    runner.run_all(to_run, jobs, [&](size_t, const EpisodeRow& r) {
      std::fprintf(out, "%s\n", to_csv(r).c_str());
      std::fflush(out);
      ++ran;
      placed += r.success;
      dropped += r.dropped;
      const auto now = std::chrono::steady_clock::now();
      if (ran == to_run.size() || now - last > std::chrono::seconds(tty ? 1 : 60)) {
        last = now;
        const double s = std::chrono::duration<double>(now - t0).count();
        const double rate = ran / std::max(s, 1e-9);
        const size_t have = mine.size() - to_run.size() + ran;
        const int bar = int(20.0 * double(have) / double(std::max<size_t>(1, mine.size())));
        std::fprintf(stderr, "%s[%s%s] %zu/%zu episodes  %.2f episodes/s  %s left  (%zu placed, %zu dropped)%s",
                     tty ? "\r" : "", std::string(size_t(bar), '#').c_str(), std::string(size_t(20 - bar), '.').c_str(),
                     have, mine.size(), rate, hms(double(to_run.size() - ran) / std::max(rate, 1e-9)).c_str(), placed,
                     dropped, tty ? "" : "\n");
      }
    });
    std::fclose(out);
    if (tty && ran) std::fprintf(stderr, "\n");
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("evaluate: %zu episodes run in %s (%.2f episodes/s), %zu in %s\n", ran, hms(s).c_str(),
                ran / std::max(s, 1e-9), mine.size(), csv.c_str());

    if (flags.on("traces")) {
      std::ofstream tr(dir + "/trace_chair.csv");
      tr << trace_csv_header() << "\n";
      for (double mass : {5.0, 2.5, 0.5}) {
        EvalEpisode e;
        e.method = "ours";
        e.object = "chair";
        e.condition = "ideal";
        e.mass = mass;
        e.seed = o.first_seed;
        std::vector<TraceRow> rows;
        const EpisodeRow r = runner.run(e, &rows);
        for (const auto& t : rows) tr << to_csv(t) << "\n";
        std::printf("trace: ours chair %.1f kg seed %lld: %zu ticks, tracking %.4f m\n", mass, (long long)e.seed,
                    rows.size(), r.tracking_error);
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "evaluate: %s\n", e.what());
    return 2;
  }
  return 0;
}
