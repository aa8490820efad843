// Load on the studio: N concurrent sessions issuing edit commands over loopback to a real
// `generate serve` (a child process), each session its own client and thread, back to back
// (or with --think-ms between commands). Prints command latency percentiles (previews are not
// requested), errors (no answer or 5xx), refusals (a 4xx: the command did not apply), and the
// server's resident memory per session.
//
// bench_studio_load [--sessions 8] [--commands 40] [--think-ms 0] [--engines 2] [--kb KB]
//                   [--text "..."]
// Exit codes: 0 measured with no errors; 1 errors or the server did not start; 2 bad flags.
#include <httplib.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "kb/default_paths.h"
#include "server_process.h"

namespace {

using Json = nlohmann::json;
using Clock = std::chrono::steady_clock;

long rssKb(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t i = std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5));
  return v[i];
}

// Commands that apply to the living room of kText, in a cycle; undo/redo keep the scene from
// drifting, selects and looks exercise the cheap paths.
const char* kCommands[] = {"move the sofa to the left", "undo", "put a vase on the table", "move the lamp to the right",
                           "undo", "undo", "redo", "select the sofa", "look at the coffee table", "enlarge the lamp",
                           "undo", "move the coffee table forward", "undo"};

}  // namespace

int main(int argc, char** argv) {
  int sessions = 8, commands = 40, think_ms = 0, engines = 2;
  std::string kb = kb::defaultKbPath();
  std::string text = "There is a living room with a sofa, a coffee table and a lamp.";
  for (int i = 1; i < argc; ++i) {
    auto next = [&](const char* name) -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "bench_studio_load: %s needs a value\n", name);
        std::exit(2);
      }
      return argv[++i];
    };
    if (!std::strcmp(argv[i], "--sessions")) sessions = std::atoi(next("--sessions"));
    else if (!std::strcmp(argv[i], "--commands")) commands = std::atoi(next("--commands"));
    else if (!std::strcmp(argv[i], "--think-ms")) think_ms = std::atoi(next("--think-ms"));
    else if (!std::strcmp(argv[i], "--engines")) engines = std::atoi(next("--engines"));
    else if (!std::strcmp(argv[i], "--kb")) kb = next("--kb");
    else if (!std::strcmp(argv[i], "--text")) text = next("--text");
    else {
      std::fprintf(stderr, "bench_studio_load: unknown flag %s\n", argv[i]);
      return 2;
    }
  }
  if (sessions < 1 || commands < 1) return 2;
  char scenes[] = "/tmp/studio-load-XXXXXX";
  if (!mkdtemp(scenes)) return 1;
  servetest::ServerProcess server({"--kb", kb, "--scenes", scenes, "--rate", "0", "--heavy-rate", "0", "--engines",
                                   std::to_string(engines), "--threads", std::to_string(std::max(8, sessions + 2))});
  if (!server.ok()) {
    std::fprintf(stderr, "bench_studio_load: the server did not start\n%s", server.log().c_str());
    return 1;
  }
  const int pid = server.pid();
  auto make = [&](httplib::Client& c, long long seed) -> std::string {
    auto r = c.Post("/api/scenes", Json{{"text", text}, {"seed", seed}}.dump(), "application/json");
    if (!r || r->status != 201) return "";
    return Json::parse(r->body)["samples"][0]["id"];
  };

  // Phase: warm up (priors, meshes, WordNet caches are shared by every session), then measure
  // the memory before the sessions exist.
  httplib::Client warm("127.0.0.1", server.port());
  warm.set_read_timeout(300, 0);
  const std::string warm_id = make(warm, 1000);
  if (warm_id.empty()) {
    std::fprintf(stderr, "bench_studio_load: generation failed\n");
    return 1;
  }
  for (const char* c : kCommands)
    warm.Post(("/api/scenes/" + warm_id + "/commands").c_str(), Json{{"command", c}}.dump(), "application/json");
  warm.Delete(("/api/scenes/" + warm_id).c_str());
  const long rss_before = rssKb(pid);

  std::vector<std::string> ids;
  for (int s = 0; s < sessions; ++s) {
    ids.push_back(make(warm, s + 1));
    if (ids.back().empty()) {
      std::fprintf(stderr, "bench_studio_load: generation %d failed\n", s + 1);
      return 1;
    }
  }
  const long rss_sessions = rssKb(pid);

  // Phase: the load.
  std::mutex mutex;
  std::vector<double> latencies;
  std::atomic<int> errors{0}, refused{0};
  std::vector<std::string> refusals;
  const auto t0 = Clock::now();
  std::vector<std::thread> threads;
  for (int s = 0; s < sessions; ++s) {
    threads.emplace_back([&, s] {
      httplib::Client c("127.0.0.1", server.port());
      c.set_read_timeout(60, 0);
      std::vector<double> mine;
      const std::string path = "/api/scenes/" + ids[static_cast<size_t>(s)] + "/commands";
      for (int k = 0; k < commands; ++k) {
        const char* command = kCommands[static_cast<size_t>(k + s) % std::size(kCommands)];
        const auto start = Clock::now();
        auto r = c.Post(path.c_str(), Json{{"command", command}}.dump(), "application/json");
        mine.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
        if (!r || r->status >= 500) {
          ++errors;
        } else if (r->status >= 400) {
          ++refused;
          std::lock_guard<std::mutex> lock(mutex);
          if (refusals.size() < 5) refusals.push_back(std::string(command) + ": " + r->body.substr(0, 160));
        }
        if (think_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(think_ms));
      }
      std::lock_guard<std::mutex> lock(mutex);
      latencies.insert(latencies.end(), mine.begin(), mine.end());
    });
  }
  for (std::thread& t : threads) t.join();
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const long rss_after = rssKb(pid);

  std::printf("studio load: %d sessions x %d commands, think %d ms, %d engines, over loopback\n", sessions, commands,
              think_ms, engines);
  std::printf("  command latency ms: p50 %.1f  p95 %.1f  p99 %.1f  max %.1f  (n = %zu)\n", percentile(latencies, 0.5),
              percentile(latencies, 0.95), percentile(latencies, 0.99), percentile(latencies, 1.0), latencies.size());
  std::printf("  throughput %.1f commands/s; errors %d; refused (4xx) %d\n", static_cast<double>(latencies.size()) / wall_s,
              errors.load(), refused.load());
  for (const std::string& r : refusals) std::printf("    refused: %s\n", r.c_str());
  std::printf("  server RSS: %.1f MB before the sessions, %.1f MB with them, %.1f MB after the load\n",
              rss_before / 1024.0, rss_sessions / 1024.0, rss_after / 1024.0);
  std::printf("  memory per session: %.2f MB when made, %.2f MB after %d commands each (undo history kept)\n",
              (rss_sessions - rss_before) / 1024.0 / sessions, (rss_after - rss_before) / 1024.0 / sessions, commands);
  server.stop();
  std::error_code ec;
  std::filesystem::remove_all(scenes, ec);
  return errors.load() == 0 ? 0 : 1;
}
