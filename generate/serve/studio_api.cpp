// StudioApi::handle(): the checks every request passes (studio_api.h's list, in that order),
// then the route: /api/... to the handlers of api_scenes.cpp and api_kb.cpp, /models/... to
// the model store, anything else to the page's folder.
#include "generate/serve/studio_api.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "api_impl.h"
#include "generate/serve/static_files.h"

namespace generate::serve {

namespace fs = std::filesystem;

HttpResponse jsonResponse(int status, const Json& body) {
  return HttpResponse{status, "application/json", body.dump(-1, ' ', false, Json::error_handler_t::replace), {}};
}

HttpResponse errorResponse(int status, const std::string& message) {
  return jsonResponse(status, Json{{"error", message}});
}

std::optional<HttpResponse> parseObjectBody(const HttpRequest& request, Json& out) {
  try {
    out = Json::parse(request.body);
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    // "[json.exception.parse_error.101] parse error at line 1, column 2: ..." without the tag.
    if (const size_t at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    return errorResponse(400, "the body is not JSON: " + what);
  } catch (const Json::out_of_range&) {
    return errorResponse(400, "the body is not JSON: a number is too large");
  }
  if (!out.is_object()) return errorResponse(400, "the body must be a JSON object");
  return std::nullopt;
}

std::optional<HttpResponse> StudioApi::Impl::takeHeavy(const HttpRequest& request, double cost) {
  const double wait = heavy.take(request.client, cost);
  if (wait <= 0) return std::nullopt;
  const int seconds = static_cast<int>(std::ceil(wait));
  HttpResponse r = errorResponse(429, "too many generations or previews from this client; try again in " +
                                          std::to_string(seconds) + " s");
  r.headers.push_back({"Retry-After", std::to_string(seconds)});
  return r;
}

namespace {

std::vector<std::string> splitPath(const std::string& path) {
  std::vector<std::string> out;
  size_t start = 1;
  while (start <= path.size()) {
    size_t end = path.find('/', start);
    if (end == std::string::npos) end = path.size();
    out.push_back(path.substr(start, end - start));
    start = end + 1;
  }
  if (!out.empty() && out.back().empty()) out.pop_back();  // "/api/scenes/" = "/api/scenes"
  return out;
}

std::string readFile(const std::string& path, bool* ok) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  *ok = static_cast<bool>(in) || in.eof();
  return s.str();
}

const char* kNoPage =
    "<!doctype html><html><head><meta charset=\"utf-8\"><title>SceneSeer studio</title></head>"
    "<body><h1>SceneSeer studio</h1><p>The page was not built: the build needs Node.js and npm "
    "(scripts/setup.sh installs them) to bundle three.js into <code>build/studio/</code>, or give "
    "<code>--page DIR</code>. The JSON API under <code>/api/</code> works without it "
    "(docs/api.md).</p></body></html>";

const char* kContentSecurityPolicy =
    "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; "
    "img-src 'self' blob: data:; connect-src 'self' blob: data:; worker-src 'self' blob:; "
    "object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";

HttpResponse serveFile(const std::string& root, const std::string& relative, bool page) {
  if (page && root.empty()) {
    if (relative.empty() || relative == "index.html")
      return HttpResponse{200, "text/html; charset=utf-8", kNoPage, {}};
    return errorResponse(404, "no such file (the page was not built)");
  }
  StaticLookup found = resolveStaticPath(root, relative);
  if (found.status != 200) return errorResponse(found.status, found.message);
  bool ok = false;
  std::string bytes = readFile(found.path, &ok);
  if (!ok) return errorResponse(404, "no such file");
  HttpResponse r{200, contentTypeFor(found.path), std::move(bytes), {}};
  // Bundles carry a content hash in their names; the page itself must be fetched anew.
  r.headers.push_back({"Cache-Control", relative.rfind("assets/", 0) == 0 ? "max-age=3600" : "no-cache"});
  return r;
}

std::string storeFromKb(EnginePool& engines) {
  Engine& e = engines.engine(0);
  std::lock_guard<std::mutex> lock(e.mutex);
  auto models = e.kb->models();
  if (!models) return "";
  for (const kb::ModelRecord& m : *models) {
    if (m.mesh_path.empty()) continue;
    std::error_code ec;
    fs::path dir = fs::canonical(fs::path(e.kb->folder()) / m.mesh_path, ec).parent_path();
    if (!ec) return dir.string();
  }
  return "";
}

}  // namespace

bool isLoopbackHost(const std::string& host) {
  return host == "localhost" || host == "::1" || host == "[::1]" || host.rfind("127.", 0) == 0;
}

std::vector<std::string> loopbackHosts(int port) {
  const std::string p = ":" + std::to_string(port);
  // Without the port too: browsers leave out :80.
  return {"127.0.0.1" + p, "localhost" + p, "[::1]" + p, "127.0.0.1", "localhost", "[::1]"};
}

StudioApi::StudioApi(StudioOptions options, EnginePool& engines, SceneStore& scenes)
    : impl_(std::make_unique<Impl>(std::move(options), engines, scenes)) {
  std::error_code ec;
  if (!impl_->options.model_store.empty())
    impl_->model_store = fs::canonical(impl_->options.model_store, ec).string();
  else
    impl_->model_store = storeFromKb(engines);
  if (ec) impl_->model_store.clear();
  if (!impl_->options.page_dir.empty() && !fs::is_regular_file(fs::path(impl_->options.page_dir) / "index.html", ec))
    impl_->options.page_dir.clear();
}

StudioApi::~StudioApi() = default;

const std::string& StudioApi::modelStore() const { return impl_->model_store; }

HttpResponse StudioApi::handle(const HttpRequest& request) {
  Impl& d = *impl_;
  auto answer = [&]() -> HttpResponse {
    // Phase: who may ask.
    if (!d.options.allowed_hosts.empty()) {
      const std::string host = request.header("host");
      bool known = false;
      for (const std::string& h : d.options.allowed_hosts) known = known || h == host;
      if (!known) return errorResponse(403, "unexpected Host header '" + host + "': the studio answers only to its own address");
    }
    if (const double wait = d.requests.take(request.client); wait > 0) {
      const int seconds = static_cast<int>(std::ceil(wait));
      HttpResponse r = errorResponse(429, "too many requests from this client; try again in " + std::to_string(seconds) + " s");
      r.headers.push_back({"Retry-After", std::to_string(seconds)});
      return r;
    }
    const std::string& m = request.method;
    if (m == "OPTIONS") return errorResponse(405, "cross-origin requests are not served (no CORS)");
    const bool changes = m == "POST" || m == "PUT" || m == "DELETE" || m == "PATCH";
    if (changes) {
      const std::string origin = request.header("origin");
      if (!origin.empty() && origin != "http://" + request.header("host"))
        return errorResponse(403, "requests from another origin (" + origin + ") are refused");
      if (!request.body.empty() && request.header("content-type").rfind("application/json", 0) != 0)
        return errorResponse(415, "send the body as application/json");
    }

    // Phase: the route.
    const std::vector<std::string> seg = splitPath(request.path);
    if (!seg.empty() && seg[0] == "api") {
      if (seg.size() >= 2 && seg[1] == "scenes") {
        if (seg.size() == 2) {
          if (m != "POST") return errorResponse(405, "POST a description to /api/scenes");
          return d.createScenes(request);
        }
        return d.sceneRoute(request, seg);
      }
      if (m != "GET" && m != "HEAD") return errorResponse(405, "this resource is read-only");
      if (seg.size() == 2 && seg[1] == "models") return d.searchModels(request);
      if (seg.size() >= 3 && seg[1] == "models") {
        std::string id = seg[2];
        for (size_t i = 3; i < seg.size(); ++i) id += "/" + seg[i];
        return d.model(id);
      }
      if (seg.size() == 3 && seg[1] == "stats") return d.stats(request, seg[2]);
      if (seg.size() == 2 && seg[1] == "categories") return d.categories();
      if (seg.size() == 2 && seg[1] == "health") {
        return jsonResponse(200, Json{{"ok", true}, {"kb", d.options.kb_label}, {"engines", d.engines.size()},
                                      {"live_sessions", d.scenes.liveCount()}, {"page", !d.options.page_dir.empty()}});
      }
      return errorResponse(404, "no such API resource: " + request.path);
    }
    if (m != "GET" && m != "HEAD") return errorResponse(405, "only GET is served here");
    if (!seg.empty() && seg[0] == "models") {
      if (d.model_store.empty()) return errorResponse(404, "the KB has no model store");
      const std::string prefix = "/models/";
      return serveFile(d.model_store, request.path.size() > prefix.size() ? request.path.substr(prefix.size()) : "", false);
    }
    return serveFile(d.options.page_dir, request.path.empty() ? "" : request.path.substr(1), true);
  };
  HttpResponse r = answer();
  // Phase: headers on every answer.
  r.headers.push_back({"X-Content-Type-Options", "nosniff"});
  r.headers.push_back({"X-Frame-Options", "DENY"});
  r.headers.push_back({"Referrer-Policy", "no-referrer"});
  r.headers.push_back({"Cross-Origin-Resource-Policy", "same-origin"});
  if (r.content_type.rfind("text/html", 0) == 0) r.headers.push_back({"Content-Security-Policy", kContentSecurityPolicy});
  bool cache_set = false;
  for (const auto& [k, v] : r.headers) cache_set = cache_set || k == "Cache-Control";
  if (!cache_set) r.headers.push_back({"Cache-Control", "no-store"});
  return r;
}

}  // namespace generate::serve
