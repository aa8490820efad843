// The studio's HTTP API and page (docs/api.md), as one handler from HttpRequest to HttpResponse:
// scenes made from text (each sample an editing session of scene_store.h), their JSON, GLB and
// preview, commands, undo and redo, direct placements, model search and KB priors, and the
// static page and model files.
//
// Security, in the order a request meets it: the Host header (when bound to loopback, only
// loopback names are accepted, against DNS rebinding); a per-client token bucket, and a second,
// smaller one for work that costs seconds (generation, previews); no CORS (OPTIONS is refused
// and no Access-Control header is ever sent; a state-changing request carrying a foreign Origin
// is refused; bodies must be application/json, which a cross-site form cannot send); size
// limits on texts and commands; ids checked before they touch the disk. Every failure is a
// 4xx with {"error": "..."}; the handler never throws and never exits.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "generate/serve/engines.h"
#include "generate/serve/http.h"
#include "generate/serve/rate_limiter.h"
#include "generate/serve/scene_store.h"

namespace generate::serve {

struct StudioOptions {
  std::string page_dir;     ///< The built page (index.html, assets/); missing: a notice page.
  std::string model_store;  ///< Folder of the model GLBs; empty: found from the KB.
  /// Host header values accepted ("127.0.0.1:8080", "localhost:8080"); empty accepts any.
  std::vector<std::string> allowed_hosts;
  double requests_per_second = 100, request_burst = 400;  ///< Every request, per client.
  double heavy_per_second = 1, heavy_burst = 24;  ///< Generation (per sample) and previews.
  size_t max_text_bytes = 2000;    ///< A description. [bytes]
  size_t max_command_bytes = 500;  ///< One command. [bytes]
  int max_samples = 6;             ///< Samples of one POST /api/scenes.
  int max_preview_px = 1600;       ///< Largest preview width or height. [px]
  int preview_threads = 2;
  std::string kb_label;  ///< How scenes' provenance names the KB.
};

class StudioApi {
 public:
  /// The pool and store must outlive the API.
  StudioApi(StudioOptions options, EnginePool& engines, SceneStore& scenes);
  ~StudioApi();

  /// Answers one request. Thread-safe.
  HttpResponse handle(const HttpRequest& request);

  /// The model store folder in use ("" when the KB has no models).
  const std::string& modelStore() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Host header values that name this machine's loopback interface on `port`.
std::vector<std::string> loopbackHosts(int port);
/// True for 127.0.0.0/8, ::1 and "localhost".
bool isLoopbackHost(const std::string& host);

}  // namespace generate::serve
