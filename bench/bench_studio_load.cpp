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
#include <map>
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

// Commands for the living room of kText, naming only the sofa (the one object every sample of
// it has), in a cycle of (edit, undo) pairs so that the scene does not drift; sessions start at
// different pairs. A move can find no room (refused, and its undo then undoes something else).
const char* kCommands[] = {"move the sofa to the left", "undo", "add a plant", "undo",
                           "look at the sofa", "undo", "move the sofa forward", "undo",
                           "enlarge the sofa", "undo", "select the sofa", "look at it"};

struct Round {
  std::vector<double> latencies, waits, applies;  ///< waits, applies: the server's Server-Timing
  std::map<std::string, std::vector<double>> by_command;
  int errors = 0, refused = 0;
  std::vector<std::string> refusals;
  double wall_s = 0;
  long rss_before = 0, rss_made = 0, rss_after = 0;
};

// Each session on its own thread and client, `commands` commands back to back (plus think).
void runLoad(int port, const std::vector<std::string>& ids, int commands, int think_ms, Round& out) {
  std::mutex mutex;
  const auto t0 = Clock::now();
  std::vector<std::thread> threads;
  for (size_t s = 0; s < ids.size(); ++s) {
    threads.emplace_back([&, s] {
      httplib::Client c("127.0.0.1", port);
      c.set_read_timeout(60, 0);
      const std::string path = "/api/scenes/" + ids[s] + "/commands";
      for (int k = 0; k < commands; ++k) {
        const char* command = kCommands[(static_cast<size_t>(k) + 2 * s) % std::size(kCommands)];
        const auto start = Clock::now();
        auto r = c.Post(path.c_str(), Json{{"command", command}}.dump(), "application/json");
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        {
          std::lock_guard<std::mutex> lock(mutex);
          out.latencies.push_back(ms);
          out.by_command[command].push_back(ms);
          if (r) {
            const std::string t = r->get_header_value("Server-Timing");
            double wait = 0, apply = 0;
            if (std::sscanf(t.c_str(), "wait;dur=%lf, apply;dur=%lf", &wait, &apply) == 2) {
              out.waits.push_back(wait);
              out.applies.push_back(apply);
            }
          }
          if (!r || r->status >= 500) {
            ++out.errors;
          } else if (r->status >= 400) {
            ++out.refused;
            if (out.refusals.size() < 5) out.refusals.push_back(std::string(command) + ": " + r->body.substr(0, 160));
          }
        }
        if (think_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(think_ms));
      }
    });
  }
  for (std::thread& t : threads) t.join();
  out.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
}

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

  // Two rounds of fresh sessions: the first warms what all sessions share (priors, WordNet,
  // the meshes of the models the commands bring in); the second is the one reported, so its
  // memory growth is what sessions themselves cost.
  httplib::Client maker("127.0.0.1", server.port());
  maker.set_read_timeout(300, 0);
  Round warm_round, round;
  for (int r = 0; r < 2; ++r) {
    Round& out = r == 0 ? warm_round : round;
    out.rss_before = rssKb(pid);
    std::vector<std::string> ids;
    for (int s = 0; s < sessions; ++s) {
      ids.push_back(make(maker, 100 * r + s + 1));
      if (ids.back().empty()) {
        std::fprintf(stderr, "bench_studio_load: generation %d failed\n", s + 1);
        return 1;
      }
    }
    out.rss_made = rssKb(pid);
    runLoad(server.port(), ids, commands, think_ms, out);
    out.rss_after = rssKb(pid);
  }

  std::printf("studio load: %d sessions x %d commands, think %d ms, %d engines, over loopback\n", sessions, commands,
              think_ms, engines);
  std::printf("  command latency ms: p50 %.1f  p95 %.1f  p99 %.1f  max %.1f  (n = %zu; warm-up round: p95 %.1f)\n",
              percentile(round.latencies, 0.5), percentile(round.latencies, 0.95), percentile(round.latencies, 0.99),
              percentile(round.latencies, 1.0), round.latencies.size(), percentile(warm_round.latencies, 0.95));
  std::printf("  inside the server: waiting for an engine p50 %.1f p95 %.1f ms; applying (editor + journal) p50 %.1f p95 %.1f ms\n",
              percentile(round.waits, 0.5), percentile(round.waits, 0.95), percentile(round.applies, 0.5),
              percentile(round.applies, 0.95));
  std::printf("  throughput %.1f commands/s; errors %d; refused (4xx) %d\n",
              static_cast<double>(round.latencies.size()) / round.wall_s, round.errors + warm_round.errors,
              round.refused + warm_round.refused);
  for (const std::string& r : round.refusals) std::printf("    refused: %s\n", r.c_str());
  for (const auto& [command, v] : round.by_command)
    std::printf("    %-32s n %3zu  p50 %6.1f  p95 %6.1f ms\n", command.c_str(), v.size(), percentile(v, 0.5),
                percentile(v, 0.95));
  std::printf("  server RSS: %.1f MB at the start of the round, %.1f MB with its sessions made, %.1f MB after the load\n",
              round.rss_before / 1024.0, round.rss_made / 1024.0, round.rss_after / 1024.0);
  std::printf("  memory per session: %.2f MB when made, %.2f MB after %d commands each (undo history kept)\n",
              (round.rss_made - round.rss_before) / 1024.0 / sessions,
              (round.rss_after - round.rss_before) / 1024.0 / sessions, commands);
  const int errors = round.errors + warm_round.errors;
  server.stop();
  std::error_code ec;
  std::filesystem::remove_all(scenes, ec);
  return errors == 0 ? 0 : 1;
}
