// viewer: watches a process group on its bus, or a recorded log, with MuJoCo's renderer: both
// arms, the object, the object's reference path, K per axis, the stage and the tracking error
// so far. In a window at the display's rate, or off screen into PNG frames (--out) and a video
// (--video, through ffmpeg). Live, it never slows the group: it only listens, its ARM_STATE
// queue holds one message (LCM drops the older ones) and each frame draws the newest state.
#include <davil/arm_state_t.hpp>
#include <davil/controller_status_t.hpp>
#include <davil/plan_t.hpp>
#include <davil/task_request_t.hpp>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include "view/bus_view.h"
#include "log/log_file.h"
#include "node/bus.h"
#include "node/flags.h"
#include "node/histogram.h"
#include "node/run_id.h"
#include "node/safe_decode.h"
#include "view/png_file.h"
#include "view/scene_view.h"

using namespace davil;

namespace {
volatile std::sig_atomic_t g_stop = 0;

// The newest message of each kind into the BusView (the live path; the log path decodes itself).
struct Feed {
  BusView* view;
  void task(const lcm::ReceiveBuffer*, const std::string&, const task_request_t* m) { view->on_task(*m); }
  void state(const lcm::ReceiveBuffer*, const std::string&, const arm_state_t* m) { view->on_state(*m); ++received; }
  void plan(const lcm::ReceiveBuffer*, const std::string&, const plan_t* m) { view->on_plan(*m); }
  void status(const lcm::ReceiveBuffer*, const std::string&, const controller_status_t* m) { view->on_status(*m); }
  int64_t received = 0;
};

double peak_rss_mb() {
  std::ifstream f("/proc/self/status");
  for (std::string line; std::getline(f, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  Flags flags("viewer", "Draws a live process group (or a recorded log) with MuJoCo's renderer.");
  flags.add("lcm-url", "udpm://239.255.76.67:7667?ttl=0", "LCM bus to watch (keep ttl=0)");
  flags.add("log", "", "an lcm-logger file to draw instead of a live bus");
  flags.add_bool("offscreen", "no window: frames go to --out and/or --video (under xvfb-run where there is no display)");
  flags.add("out", "", "directory for PNG frames (must exist)");
  flags.add("video", "", "an .mp4 file made from the frames with ffmpeg (25 frames per second)");
  flags.add("every", "40", "off screen: a frame every N ticks of simulated time (40: 25 per simulated second)");
  flags.add("ticks", "", "off screen: only these ticks, comma-separated (from a log: exactly those states)");
  flags.add("seconds", "0", "live: stop after this long (0: until the window closes or Ctrl-C)");
  flags.add("object", "chair", "the scene until a TASK_REQUEST or PLAN names one");
  flags.add("mass", "1", "kg, likewise");
  flags.add_bool("bare", "the scene alone: no path, no text (to compare with render_episode --bare)");
  flags.add("width", "800", "pixels");
  flags.add("height", "600", "pixels");
  add_run_id_flag(flags);
  int code = 0;
  if (!flags.parse(argc, argv, &code)) return code;
  std::signal(SIGINT, [](int) { g_stop = 1; });
  std::signal(SIGTERM, [](int) { g_stop = 1; });
  std::signal(SIGPIPE, SIG_IGN);  // a dead ffmpeg is an error message, not a silent death
  try {
    const bool offscreen = flags.on("offscreen"), bare = flags.on("bare");
    const std::string out = flags.str("out"), video = flags.str("video"), log_path = flags.str("log");
    const int64_t every = flags.integer("every", 1, 1000000);
    std::set<int64_t> ticks;
    std::stringstream ts(flags.str("ticks"));
    for (std::string t; std::getline(ts, t, ',');) {
      char* end = nullptr;
      const long long v = std::strtoll(t.c_str(), &end, 10);
      if (t.empty() || *end != '\0' || v < 0) throw std::invalid_argument("--ticks: '" + t + "' is not a tick (a whole number >= 0)");
      ticks.insert(v);
    }
    if (offscreen && out.empty() && video.empty()) throw std::invalid_argument("--offscreen needs --out DIR or --video FILE");
    if (!video.empty() && std::system("command -v ffmpeg > /dev/null 2>&1") != 0)
      throw std::runtime_error("--video needs ffmpeg (apt-get install ffmpeg; tools/setup.sh installs it)");
    const int W = int(flags.integer("width", 16, 8192)), H = int(flags.integer("height", 16, 8192));

    // A bad log is named before any window opens.
    const std::unique_ptr<lcm::LogFile> log = log_path.empty() ? nullptr : open_log(log_path);
    BusView view(run_id_from_flags(flags));
    SceneView sv(W, H, !offscreen, "DA-VIL viewer");
    std::unique_ptr<Scene> scene;
    std::string scene_key;
    auto ensure_scene = [&] {
      const std::string obj = view.object().empty() ? flags.str("object") : view.object();
      const double mass = view.object().empty() ? flags.num("mass") : view.mass();
      const std::string key = obj + "/" + std::to_string(mass);
      if (key == scene_key) return;
      scene = std::make_unique<Scene>(SceneConfig{default_models_dir(), obj, mass});
      sv.use_model(scene->model());
      scene_key = key;
    };
    FILE* ffmpeg = nullptr;
    int frames = 0;
    LogHistogram lag_ms;
    auto frame = [&](bool write) {
      ensure_scene();
      view.apply(*scene);
      sv.draw(scene->model(), const_cast<mjData*>(scene->data()), bare ? std::vector<Eigen::Vector3d>{} : view.path(),
              bare ? "" : view.top_text(), bare ? "" : view.bottom_text());
      ++frames;
      if (!write) return;
      const std::vector<unsigned char> rgb = sv.pixels();
      if (!out.empty()) {
        char path[1024];
        std::snprintf(path, sizeof path, "%s/%s_%06lld.png", out.c_str(), scene->config().object.c_str(), (long long)view.state().tick);
        if (!write_png(path, sv.width(), sv.height(), rgb)) throw std::runtime_error(std::string("cannot write ") + path);
      }
      if (!video.empty()) {
        if (!ffmpeg) {
          char cmd[1400];
          std::snprintf(cmd, sizeof cmd,
                        "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgb24 -s %dx%d -r 25 -i - -pix_fmt yuv420p -vcodec libx264 '%s'",
                        sv.width(), sv.height(), video.c_str());
          ffmpeg = popen(cmd, "w");
          if (!ffmpeg) throw std::runtime_error("cannot start ffmpeg (apt-get install ffmpeg)");
        }
        if (std::fwrite(rgb.data(), 1, rgb.size(), ffmpeg) != rgb.size()) throw std::runtime_error("ffmpeg stopped taking frames");
      }
    };
    auto due = [&](int64_t tick, int64_t* next) {  // off screen: this state's frame is due
      if (!ticks.empty()) return ticks.count(tick) > 0;
      if (tick < *next - every) *next = 0;  // a new episode starts the ticks again
      if (tick < *next) return false;
      *next = (tick / every + 1) * every;
      return true;
    };
    int64_t next = 0, received = 0;
    if (!log_path.empty()) {
      // A log: every state is there, so the frames are exactly the ticks asked for.
      long long events = 0;
      while (const lcm::LogEvent* ev = log->readNextEvent()) {
        ++events;
        const std::string& c = ev->channel;
        if (c == channel::kArmState) {
          arm_state_t m;
          if (!safe_decode(ev->data, int(ev->datalen), &m)) continue;
          const int64_t before = view.states();
          view.on_state(m);
          ++received;
          if (view.states() != before && (offscreen ? due(m.tick, &next) : true)) {
            frame(offscreen);
            if (!offscreen && !sv.present()) break;
          }
        } else if (c == channel::kPlan) {
          plan_t m;
          if (safe_decode(ev->data, int(ev->datalen), &m)) view.on_plan(m);
        } else if (c == channel::kTaskRequest) {
          task_request_t m;
          if (safe_decode(ev->data, int(ev->datalen), &m)) view.on_task(m);
        } else if (c == channel::kControllerStatus || c == channel::kControllerStatus10Hz) {
          controller_status_t m;
          if (safe_decode(ev->data, int(ev->datalen), &m)) view.on_status(m);
        }
        if (g_stop) break;
      }
      require_events(log_path, events);
    } else {
      const std::string url = flags.str("lcm-url");
      lcm::LCM lcm(url);
      require_good(lcm, url);
      Feed feed{&view};
      Subscriptions subs;
      subs.add(lcm, channel::kTaskRequest, &feed, &Feed::task);
      // One queued state at most: LCM drops older ones while a frame is drawn, so a 1 kHz stream
      // costs the viewer nothing it has to catch up on.
      subs.add(lcm, channel::kArmState, &feed, &Feed::state)->setQueueCapacity(1);
      subs.add(lcm, channel::kPlan, &feed, &Feed::plan);
      subs.add(lcm, channel::kControllerStatus10Hz, &feed, &Feed::status)->setQueueCapacity(2);
      const double seconds = flags.num("seconds", 0, 1e6);
      const int64_t end_us = seconds > 0 ? monotonic_us() + int64_t(seconds * 1e6) : INT64_MAX;
      int64_t drawn = -1;
      while (!g_stop && monotonic_us() < end_us) {
        lcm.handleTimeout(offscreen ? 5 : 1);
        while (lcm.handleTimeout(0) > 0) {
        }
        if (!view.has_state() || view.states() == drawn) continue;
        drawn = view.states();
        if (offscreen && !due(view.state().tick, &next)) continue;
        lag_ms.add(std::max(0.0, double(wall_us() - view.state().utime) * 1e-3));
        frame(offscreen);
        if (!offscreen && !sv.present()) break;
      }
      received = feed.received;
    }
    if (ffmpeg && pclose(ffmpeg) != 0) throw std::runtime_error("ffmpeg failed to write " + video);
    std::printf("viewer: %d frames, %lld states received, %lld drawn or passed over", frames, (long long)received,
                (long long)view.states());
    if (lag_ms.count() > 0)
      std::printf("; lag behind the state's time p50 %.1f ms, p99 %.1f ms, max %.1f ms", lag_ms.percentile(0.5), lag_ms.percentile(0.99),
                  lag_ms.max());
    std::printf("; peak memory %.1f MB\n", peak_rss_mb());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "viewer: %s\n", e.what());
    return 2;
  }
  return 0;
}
