// The HttpServer of http.h over cpp-httplib (Debian's libcpp-httplib-dev): the only file that
// includes httplib.h. It copies each httplib request into an HttpRequest, calls the handler on
// one of a fixed pool of threads, and copies the HttpResponse back. Errors httplib answers by
// itself (a body over the limit: 413, a malformed request line: 400) get a JSON message too.
// Exceptions never leave this file: a handler that throws answers 500.
#include <httplib.h>

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>

#include "generate/serve/http.h"

namespace generate::serve {

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string errorBody(const std::string& message) {
  return nlohmann::json{{"error", message}}.dump();
}

const char* reasonFor(int status) {
  switch (status) {
    case 400: return "the request is malformed";
    case 404: return "not found";
    case 408: return "the request took too long to arrive";
    case 413: return "the request body is larger than the server accepts";
    case 414: return "the request target is too long";
    case 416: return "the requested range cannot be served";
    case 431: return "the request headers are too large";
    case 500: return "the server failed while answering";
    case 503: return "the server is busy";
    default: return "the request was not served";
  }
}

}  // namespace

std::string HttpRequest::header(const std::string& name) const {
  auto it = headers.find(name);
  return it == headers.end() ? "" : it->second;
}

std::string HttpRequest::param(const std::string& name) const {
  auto it = query.find(name);
  return it == query.end() ? "" : it->second;
}

struct HttpServer::Impl {
  httplib::Server server;
  HttpHandler handler;
  HttpServerOptions options;
  int port = 0;
};

HttpServer::HttpServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
HttpServer::~HttpServer() { stop(); }

kb::Result<std::unique_ptr<HttpServer>> HttpServer::bind(const HttpServerOptions& options,
                                                         HttpHandler handler) {
  auto impl = std::make_unique<Impl>();
  impl->handler = std::move(handler);
  impl->options = options;
  httplib::Server& s = impl->server;
  const int threads = std::clamp(options.threads, 1, 256);
  s.new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<size_t>(threads)); };
  s.set_payload_max_length(options.max_body_bytes);
  s.set_read_timeout(options.read_timeout_s, 0);
  s.set_write_timeout(options.read_timeout_s, 0);
  s.set_keep_alive_timeout(5);
  s.set_keep_alive_max_count(1000);
  s.set_tcp_nodelay(true);

  Impl* self = impl.get();
  auto serve = [self](const httplib::Request& req, httplib::Response& res) {
    HttpRequest r;
    r.method = req.method;
    r.path = req.path;
    r.target = req.target;
    for (const auto& [k, v] : req.params) r.query.emplace(k, v);
    for (const auto& [k, v] : req.headers) r.headers.emplace(lower(k), v);
    r.body = req.body;
    r.client = req.remote_addr;
    HttpResponse out;
    if (r.target.size() > self->options.max_target_bytes) {
      out.status = 414;
      out.body = errorBody(reasonFor(414));
    } else {
      try {
        out = self->handler(r);
      } catch (const std::exception& e) {
        out = HttpResponse{500, "application/json", errorBody(std::string("internal error: ") + e.what()), {}};
      } catch (...) {
        out = HttpResponse{500, "application/json", errorBody("internal error"), {}};
      }
    }
    res.status = out.status;
    for (const auto& [k, v] : out.headers) res.set_header(k, v);
    res.set_content(std::move(out.body), out.content_type);
  };
  const std::string any = R"(/.*)";
  s.Get(any, serve);
  s.Post(any, serve);
  s.Put(any, serve);
  s.Patch(any, serve);
  s.Delete(any, serve);
  s.Options(any, serve);
  s.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    res.set_content(errorBody(reasonFor(res.status)), "application/json");
    res.set_header("X-Content-Type-Options", "nosniff");
    return httplib::Server::HandlerResponse::Handled;
  }));
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr) {
    res.status = 500;
    res.set_content(errorBody(reasonFor(500)), "application/json");
  });

  try {
    if (options.port == 0) {
      impl->port = s.bind_to_any_port(options.host);
      if (impl->port <= 0) return kb::fail("cannot listen on " + options.host + " (any port)");
    } else {
      if (!s.bind_to_port(options.host, options.port))
        return kb::fail("cannot listen on " + options.host + ":" + std::to_string(options.port) +
                        " (taken, or not an address of this machine)");
      impl->port = options.port;
    }
  } catch (const std::exception& e) {
    return kb::fail("cannot listen on " + options.host + ": " + e.what());
  }
  return std::unique_ptr<HttpServer>(new HttpServer(std::move(impl)));
}

int HttpServer::port() const { return impl_->port; }

kb::Status HttpServer::run() {
  try {
    if (!impl_->server.listen_after_bind()) return kb::fail("the server stopped with an error");
  } catch (const std::exception& e) {
    return kb::fail(std::string("the server stopped: ") + e.what());
  }
  return kb::ok();
}

void HttpServer::stop() {
  if (impl_) impl_->server.stop();
}

}  // namespace generate::serve
