// Inside StudioApi (studio_api.h): the state the handlers share and the helpers they answer
// with. Private to generate/serve; the handlers are split by what they serve (api_scenes.cpp,
// api_kb.cpp; routing, checks and static files in studio_api.cpp).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "generate/serve/studio_api.h"

namespace generate::serve {

using Json = nlohmann::json;

/// A JSON answer.
HttpResponse jsonResponse(int status, const Json& body);
/// {"error": message} with a status.
HttpResponse errorResponse(int status, const std::string& message);
/// The body as a JSON object, or the 400 to answer (the parser's message, with line and column).
std::optional<HttpResponse> parseObjectBody(const HttpRequest& request, Json& out);

struct StudioApi::Impl {
  Impl(StudioOptions o, EnginePool& e, SceneStore& s)
      : options(std::move(o)),
        engines(e),
        scenes(s),
        requests(options.requests_per_second, options.request_burst),
        heavy(options.heavy_per_second, options.heavy_burst) {}

  StudioOptions options;
  EnginePool& engines;
  SceneStore& scenes;
  RateLimiter requests, heavy;
  std::string model_store;  ///< Resolved folder, "" when none.

  /// A 429 when the client's heavy bucket lacks `cost`, else nullopt (tokens taken).
  std::optional<HttpResponse> takeHeavy(const HttpRequest& request, double cost);

  // api_scenes.cpp
  HttpResponse createScenes(const HttpRequest& request);
  HttpResponse sceneRoute(const HttpRequest& request, const std::vector<std::string>& segments);

  // api_kb.cpp
  HttpResponse searchModels(const HttpRequest& request);
  HttpResponse model(const std::string& id);
  HttpResponse stats(const HttpRequest& request, const std::string& category);
  HttpResponse categories();
  /// The URL of a model's GLB under /models/, or "" when it is not in the store.
  std::string meshUrl(const std::string& mesh_path) const;
};

}  // namespace generate::serve
