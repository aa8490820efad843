// `generate serve`: opens the engines, the scene store and the API, binds, prints the address
// (one line, "studio: http://HOST:PORT/", which scripts wait for), and serves until SIGINT or
// SIGTERM, which a thread waits for with sigwait so that no handler runs on a signal.
#include "serve_command.h"

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <pthread.h>
#include <thread>

#include "generate/serve/http.h"
#include "generate/serve/studio_api.h"
#include "kb/default_paths.h"

#ifndef SCENESEER_STUDIO_PAGE_DIR
#define SCENESEER_STUDIO_PAGE_DIR ""
#endif

int runServe(const ServeSettings& settings) {
  using namespace generate::serve;
  if (settings.port < 0 || settings.port > 65535) {
    std::fprintf(stderr, "generate serve: --port must be 0..65535\n");
    return 2;
  }
  const bool loopback = isLoopbackHost(settings.host);
  if (!loopback) {
    std::fprintf(stderr,
                 "generate serve: warning: listening on %s, not loopback: anyone who can reach this "
                 "address can generate and edit scenes here (there are no accounts)\n",
                 settings.host.c_str());
  }
  // Signals go to the waiting thread only: block them before any thread starts.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  const std::string kb_path = settings.kb_path.empty() ? kb::defaultKbPath() : settings.kb_path;
  auto engines = EnginePool::open(kb_path, settings.engines);
  if (!engines) {
    std::fprintf(stderr, "generate serve: %s\n", engines.error().message.c_str());
    return 1;
  }
  auto store = SceneStore::open(**engines, settings.scenes_dir);
  if (!store) {
    std::fprintf(stderr, "generate serve: %s\n", store.error().message.c_str());
    return 1;
  }
  StudioOptions options;
  const char* env_page = std::getenv("SCENESEER_STUDIO_PAGE");
  // --page, else $SCENESEER_STUDIO_PAGE, else the installed prefix's or the build's page.
  const std::string share = kb::installedShareDir();
  options.page_dir = !settings.page_dir.empty() ? settings.page_dir
                     : (env_page && *env_page) ? env_page
                     : !share.empty()          ? share + "/studio"
                                               : SCENESEER_STUDIO_PAGE_DIR;
  options.requests_per_second = settings.rate;
  options.heavy_per_second = settings.heavy_rate;
  options.kb_label = std::filesystem::path(kb_path).filename().string();  // no server paths to clients

  HttpServerOptions http;
  http.host = settings.host;
  http.port = settings.port;
  http.threads = settings.threads;
  // The API is made before binding; the Host check needs the port, so it is filled in after.
  std::unique_ptr<StudioApi> api;
  auto server = HttpServer::bind(http, [&api](const HttpRequest& r) { return api->handle(r); });
  if (!server) {
    std::fprintf(stderr, "generate serve: %s\n", server.error().message.c_str());
    return 1;
  }
  const int port = (*server)->port();
  if (loopback) options.allowed_hosts = loopbackHosts(port);
  api = std::make_unique<StudioApi>(options, **engines, **store);

  const std::string shown = settings.host.find(':') != std::string::npos ? "[" + settings.host + "]" : settings.host;
  std::printf("studio: http://%s:%d/\n", shown.c_str(), port);
  if (!settings.quiet) {
    std::printf("  KB %s, %zu engines; scenes in %s\n", kb_path.c_str(), (*engines)->size(), settings.scenes_dir.c_str());
    std::error_code ec;
    if (options.page_dir.empty() || !std::filesystem::is_regular_file(options.page_dir + "/index.html", ec))
      std::printf("  page: not built (no npm at build time?): the API still works\n");
    std::printf("  stop with Ctrl+C\n");
  }
  std::fflush(stdout);

  std::atomic<bool> signalled{false};
  std::thread waiter([&] {
    int signal = 0;
    sigwait(&signals, &signal);
    signalled = true;
    (*server)->stop();
  });
  kb::Status served = (*server)->run();
  // run() also ends when the socket fails; wake the waiter so it can be joined.
  if (!signalled) pthread_kill(waiter.native_handle(), SIGTERM);
  waiter.join();
  if (!served) {
    std::fprintf(stderr, "generate serve: %s\n", served.error().message.c_str());
    return 1;
  }
  return 0;
}
