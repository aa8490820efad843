// The HTTP server the studio runs on, as plain types: a request, a response, a handler, and a
// server that binds, serves until stopped and says which port it got. cpp-httplib lives only in
// http_server_httplib.cpp; nothing here names it, so the API (studio_api.h) is tested without
// a socket and the library could be swapped.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "kb/result.h"

namespace generate::serve {

struct HttpRequest {
  std::string method;  ///< "GET", "POST", ...
  std::string path;    ///< Percent-decoded path, without the query ("/api/scenes/ab12").
  std::string target;  ///< The request target as sent, undecoded ("/a%2e%2e/b?q=1").
  std::multimap<std::string, std::string> query;  ///< Decoded query parameters.
  std::map<std::string, std::string> headers;     ///< Names lower-cased.
  std::string body;
  std::string client;  ///< The peer's address ("127.0.0.1"), the key of rate limits.

  /// A header's value, or "" (name in lower case).
  std::string header(const std::string& name) const;
  /// The first value of a query parameter, or "".
  std::string param(const std::string& name) const;
};

struct HttpResponse {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::vector<std::pair<std::string, std::string>> headers;
};

using HttpHandler = std::function<HttpResponse(const HttpRequest&)>;

struct HttpServerOptions {
  std::string host = "127.0.0.1";
  int port = 8080;                      ///< 0: any free port (see HttpServer::port()).
  size_t max_body_bytes = 256 * 1024;   ///< Larger bodies get 413 before the handler runs.
  size_t max_target_bytes = 4096;       ///< Longer request targets get 414.
  int threads = 16;                     ///< Requests served at once (keep-alive holds one each).
  int read_timeout_s = 10;              ///< A client that sends nothing for this long is dropped.
};

class HttpServer {
 public:
  /// Binds the socket. Errors: the address is not available or the port is taken.
  static kb::Result<std::unique_ptr<HttpServer>> bind(const HttpServerOptions& options,
                                                      HttpHandler handler);
  ~HttpServer();
  /// The bound port (the chosen one when options.port was 0).
  int port() const;
  /// Serves until stop() is called (from another thread or a signal-waiting thread).
  kb::Status run();
  /// Makes run() return; safe to call from any thread, more than once.
  void stop();

 private:
  struct Impl;
  explicit HttpServer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace generate::serve
